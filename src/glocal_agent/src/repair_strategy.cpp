#include "glocal_agent/repair_strategy.h"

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

std::unique_ptr<RepairStrategy> makeRepairStrategy(const glocal::RunConfig& c) {
  using glocal::Approach;
  if (c.approach == Approach::Glocal) return std::make_unique<PaperStrategy>();
  if (c.approach != Approach::Adaptive) return nullptr;
  switch (c.replan_strategy) {
    case glocal::ReplanStrategy::Paper: return std::make_unique<PaperStrategy>();
    case glocal::ReplanStrategy::TaskCount: return std::make_unique<TaskCountStrategy>(c.strategy_max_tasks);
    case glocal::ReplanStrategy::Makespan: return std::make_unique<MakespanStrategy>(c.strategy_max_degradation);
    case glocal::ReplanStrategy::Latency: {
      const int ticks = c.replan_model == glocal::ReplanModel::Deterministic ? c.replan_ticks : c.expected_replan_ticks;
      return std::make_unique<LatencyStrategy>(ticks * c.tick_s, c.strategy_planner_factor);
    }
  }
  return nullptr;
}

RepairDecision decideRepair(const RepairStrategy* strategy, const glocal::Mission& mission, const WorldView& world,
                            const std::vector<int>& tasks, int failed_agent, int lost_capability,
                            const std::vector<double>& dispositions, glocal::WonTaskInsertion insertion,
                            bool victim_stays) {
  if (!strategy || failed_agent < 0) return RepairDecision::Local;
  return strategy->decide(
      forecastRepair(mission, world, tasks, failed_agent, lost_capability, dispositions, insertion, victim_stays));
}

}  // namespace glocal_agent
