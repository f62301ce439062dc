#pragma once
// The lookahead strategy's prediction of a global re-plan (config/agent.yaml replan_strategy
// lookahead, docs/research.md): the survivors run the planner's own GA, with the planner's
// parameters, on the state a failure leaves, and take that plan's longest remaining route as the
// planner's result. ROS-free. Deterministic, so every survivor predicts the same plan from the same
// world state: the GA's seed comes from the run's planner seed and either the failure tick (`own`:
// an independent draw of the planner's search) or the id the planner's next plan will have
// (`planner`: the planner's own draw, so the prediction is the plan the planner would make from
// that state; a bound for the study, docs/research.md, not a deployable rule).
#include <cstdint>
#include <map>
#include <mutex>
#include <tuple>

#include "glocal_agent/agent_core.h"
#include "glocal_core/mission.h"
#include "glocal_core/run_config.h"
#include "glocal_planner/ga_params.h"

namespace glocal_agent {

class PlannerLookahead {
 public:
  // `run_ga`: the planner's parameters with the run seed combined (glocal_planner::runGaParams);
  // `share` in (0, 1]: the share of its generations the prediction runs. Throws
  // std::invalid_argument when the planner search is time-limited (planner/time_limit_s > 0): its
  // result would depend on each agent's machine and load.
  PlannerLookahead(const glocal_planner::GaParams& run_ga, double share,
                   glocal::LookaheadSeed seed = glocal::LookaheadSeed::Own);

  // The longest remaining route [s] of the plan the GA makes once `failed_agent` broke (or, with
  // `lost_capability` >= 0, lost that capability; -1: nobody changed, as for a task blocked for a
  // robot, which the planner is not told of), measured as the local forecast measures its
  // routes (from the agents' positions, no work counted done, no way home); infinity when some
  // pending task is left with no live capable agent. `next_plan_id`: the id the planner's next plan
  // will have (its seed under LookaheadSeed::Planner). Memoised per (tick, agent, capability, plan
  // id): the sessions of one process (glocal_sim) share one lookahead and ask the same question.
  double makespanAfter(const glocal::Mission& mission, const WorldView& world, int failed_agent, int lost_capability,
                       std::uint64_t next_plan_id = 0) const;

  const glocal_planner::GaParams& params() const { return ga_; }

 private:
  glocal_planner::GaParams ga_;
  glocal::LookaheadSeed seed_;
  mutable std::mutex mutex_;
  mutable std::map<std::tuple<std::uint32_t, int, int, std::uint64_t>, double> memo_;
};

}  // namespace glocal_agent
