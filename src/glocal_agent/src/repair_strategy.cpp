#include "glocal_agent/repair_strategy.h"

#include <stdexcept>

namespace glocal_agent {

RepairDecision TaskCountStrategy::decide(const RepairForecast& f) const {
  return f.tasks > static_cast<std::size_t>(max_tasks_) ? RepairDecision::Planner : RepairDecision::Local;
}

RepairDecision MakespanStrategy::decide(const RepairForecast& f) const {
  return f.local_s <= (1.0 + max_degradation_) * f.current_s ? RepairDecision::Local : RepairDecision::Planner;
}

RepairDecision LatencyStrategy::decide(const RepairForecast& f) const {
  return planner_factor_ * f.planner_s + replan_cost_s_ < f.local_s ? RepairDecision::Planner : RepairDecision::Local;
}

namespace {
// What a re-plan costs in mission time [s]: the agents idle for its ticks.
double replanCost_s(const glocal::RunConfig& c) {
  const int ticks = c.replan_model == glocal::ReplanModel::Deterministic ? c.replan_ticks : c.expected_replan_ticks;
  return ticks * c.tick_s;
}
}  // namespace

std::unique_ptr<RepairStrategy> makeRepairStrategy(const glocal::RunConfig& c) {
  using glocal::Approach;
  if (c.approach == Approach::Glocal) return std::make_unique<PaperStrategy>();
  if (c.approach != Approach::Adaptive) return nullptr;
  switch (c.replan_strategy) {
    case glocal::ReplanStrategy::Paper: return std::make_unique<PaperStrategy>();
    case glocal::ReplanStrategy::TaskCount: return std::make_unique<TaskCountStrategy>(c.strategy_max_tasks);
    case glocal::ReplanStrategy::Makespan: return std::make_unique<MakespanStrategy>(c.strategy_max_degradation);
    case glocal::ReplanStrategy::Latency:
      return std::make_unique<LatencyStrategy>(replanCost_s(c), c.strategy_planner_factor);
    case glocal::ReplanStrategy::Lookahead:
      return std::make_unique<LookaheadStrategy>(replanCost_s(c));
    case glocal::ReplanStrategy::LookaheadLast:
      return std::make_unique<LookaheadLastStrategy>(replanCost_s(c), c.strategy_planner_factor, c.failures);
  }
  return nullptr;
}

RepairDecision decideRepair(const RepairStrategy* strategy, const glocal::Mission& mission, const WorldView& world,
                            const std::vector<int>& tasks, int failed_agent, int lost_capability,
                            const std::vector<double>& dispositions, glocal::WonTaskInsertion insertion,
                            bool victim_stays, const PlannerLookahead* lookahead, std::uint64_t next_plan_id) {
  if (!strategy || failed_agent < 0) return RepairDecision::Local;
  RepairForecast f =
      forecastRepair(mission, world, tasks, failed_agent, lost_capability, dispositions, insertion, victim_stays);
  if (strategy->wantsLookahead(f)) {
    if (!lookahead) throw std::logic_error("replan_strategy lookahead without a PlannerLookahead");
    f.planner_s =
        lookahead->makespanAfter(mission, world, victim_stays ? -1 : failed_agent, lost_capability, next_plan_id);
  }
  return strategy->decide(f);
}

}  // namespace glocal_agent
