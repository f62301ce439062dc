#include "glocal_agent/planner_lookahead.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "glocal_core/mission_error.h"
#include "glocal_core/planning_problem.h"
#include "glocal_core/route_time.h"
#include "glocal_planner/mission_planner.h"

namespace glocal_agent {

namespace {
// Far from the planner's plan ids (0, 1, 2, ... per run): a prediction never repeats a seed the
// planner draws.
constexpr std::uint64_t kLookaheadPlanIds = 1'000'000'000ULL;
}  // namespace

PlannerLookahead::PlannerLookahead(const glocal_planner::GaParams& run_ga, double share, glocal::LookaheadSeed seed)
    : ga_(run_ga), seed_(seed) {
  if (ga_.time_limit_s > 0) {
    throw std::invalid_argument("agent/replan_strategy lookahead: planner/time_limit_s is " +
                                std::to_string(ga_.time_limit_s) +
                                ", must be 0 (a time-limited search predicts differently on each agent)");
  }
  if (!(share > 0 && share <= 1)) {
    throw std::invalid_argument("agent/strategy_lookahead_share " + std::to_string(share) + " must be in (0, 1]");
  }
  ga_.generations = std::max(1, static_cast<int>(std::lround(share * ga_.generations)));
}

double PlannerLookahead::makespanAfter(const glocal::Mission& mission, const WorldView& world, int failed_agent,
                                       int lost_capability, std::uint64_t next_plan_id) const {
  const auto key = std::make_tuple(world.tick, failed_agent, lost_capability, next_plan_id);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = memo_.find(key); it != memo_.end()) return it->second;
  }
  // The state the planner would re-plan from (as glocal_sim's and the planner node's progress):
  // positions, completions, broken agents and lost capabilities, no task counted in progress.
  glocal::MissionProgress progress = glocal::startProgress(mission);
  progress.completed = world.completed;
  for (std::size_t a = 0; a < mission.agents.size(); ++a) {
    progress.agents[a].position = world.positions[a];
    progress.agents[a].broken = world.broken[a];
    progress.agents[a].lost = world.lost[a];
  }
  if (failed_agent >= 0 && lost_capability >= 0) {
    progress.agents[failed_agent].lost |= glocal::CapabilityMask{1} << lost_capability;
  } else if (failed_agent >= 0) {
    progress.agents[failed_agent].broken = true;
  }
  double longest = 0.0;
  try {
    const std::uint64_t plan_id =
        seed_ == glocal::LookaheadSeed::Planner ? next_plan_id : kLookaheadPlanIds + world.tick;
    const glocal::Plan plan =
        glocal_planner::planMission(mission, glocal::replanningProblem(mission, progress), ga_, plan_id);
    for (std::size_t a = 0; a < plan.assignments.size(); ++a) {
      if (progress.agents[a].broken) continue;
      longest = std::max(longest, glocal::remainingRouteTime_s(mission, world.positions[a], plan.assignments[a], -1,
                                                               0.0, glocal::WayHome::Excluded, world.positions[a]));
    }
  } catch (const glocal::MissionError&) {
    longest = std::numeric_limits<double>::infinity();  // a pending task no live agent can do
  } catch (const std::invalid_argument&) {
    longest = std::numeric_limits<double>::infinity();  // the same, as the GA finds it (no live agent at all)
  }
  std::lock_guard<std::mutex> lock(mutex_);
  memo_.emplace(key, longest);
  return longest;
}

}  // namespace glocal_agent
