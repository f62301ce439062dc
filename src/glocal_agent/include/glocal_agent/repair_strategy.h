#pragma once
// The adaptive approach's decision (docs/design.md §11, config/agent.yaml `replan_strategy`):
// when a failure is announced, repair it locally (the help-request protocol, the planner only as
// the paper's fallback) or call the planner at once. ROS-free; each rule is one small class.
#include <memory>

#include "glocal_agent/planner_lookahead.h"
#include "glocal_agent/repair_forecast.h"
#include "glocal_core/run_config.h"

namespace glocal_agent {

enum class RepairDecision { Local, Planner };

class RepairStrategy {
 public:
  virtual ~RepairStrategy() = default;
  virtual RepairDecision decide(const RepairForecast& forecast) const = 0;
  // True when the rule may need the PlannerLookahead's prediction as the forecast's planner_s;
  // wantsLookahead says whether this forecast does.
  virtual bool needsLookahead() const { return false; }
  virtual bool wantsLookahead(const RepairForecast&) const { return needsLookahead(); }
};

// The paper: always try locally first.
class PaperStrategy : public RepairStrategy {
 public:
  RepairDecision decide(const RepairForecast&) const override { return RepairDecision::Local; }
};

// More than `max_tasks` tasks to repair: the planner.
class TaskCountStrategy : public RepairStrategy {
 public:
  explicit TaskCountStrategy(int max_tasks) : max_tasks_(max_tasks) {}
  RepairDecision decide(const RepairForecast& f) const override;

 private:
  int max_tasks_;
};

// Locally while the predicted makespan stays within (1 + max_degradation) x the current plan's.
class MakespanStrategy : public RepairStrategy {
 public:
  explicit MakespanStrategy(double max_degradation) : max_degradation_(max_degradation) {}
  RepairDecision decide(const RepairForecast& f) const override;

 private:
  double max_degradation_;
};

// The planner when its estimated result (planner_factor x the forecast's even spread) plus what
// the re-plan costs in mission time (every agent idles meanwhile) beats the predicted local repair.
class LatencyStrategy : public RepairStrategy {
 public:
  LatencyStrategy(double replan_cost_s, double planner_factor = 1.0)
      : replan_cost_s_(replan_cost_s), planner_factor_(planner_factor) {}
  RepairDecision decide(const RepairForecast& f) const override;

 private:
  double replan_cost_s_;
  double planner_factor_;
};

// The latency rule on the planner's result predicted by a PlannerLookahead (planner_s replaced
// by its plan's longest route, factor 1): the planner when prediction + re-plan cost < local.
class LookaheadStrategy : public LatencyStrategy {
 public:
  explicit LookaheadStrategy(double replan_cost_s) : LatencyStrategy(replan_cost_s, 1.0) {}
  bool needsLookahead() const override { return true; }
};

// A bound for the study, told the failures of the run (environment/failures, a run parameter no
// team observes): the latency rule (its factor on the even spread) while more failures are to
// come, the lookahead's rule at the last one.
class LookaheadLastStrategy : public RepairStrategy {
 public:
  LookaheadLastStrategy(double replan_cost_s, double planner_factor, int failures)
      : before_last_(replan_cost_s, planner_factor), last_(replan_cost_s), failures_(failures) {}
  RepairDecision decide(const RepairForecast& f) const override {
    return wantsLookahead(f) ? last_.decide(f) : before_last_.decide(f);
  }
  bool needsLookahead() const override { return true; }
  bool wantsLookahead(const RepairForecast& f) const override { return f.failures_so_far >= failures_; }

 private:
  LatencyStrategy before_last_;
  LookaheadStrategy last_;
  int failures_;
};

// The strategy of a run: adaptive → agent/replan_strategy with its parameters (the re-plan cost
// of `latency`, `lookahead` and `lookahead_last` is replan_ticks in the deterministic model,
// agent/expected_replan_ticks in the real-time one, times tick_s); glocal → paper; planner and
// agents take no such decision (null).
std::unique_ptr<RepairStrategy> makeRepairStrategy(const glocal::RunConfig& config);

// The decision of a NegotiationPort for one job, from this agent's world view: Local without a
// strategy or for an allocation round (failed_agent < 0), else the strategy on the forecast
// (with `lookahead`'s prediction as planner_s when the strategy needs it, `next_plan_id` the id of
// the planner's next plan; std::logic_error when it needs one and `lookahead` is null).
RepairDecision decideRepair(const RepairStrategy* strategy, const glocal::Mission& mission, const WorldView& world,
                            const std::vector<int>& tasks, int failed_agent, int lost_capability,
                            const std::vector<double>& dispositions,
                            glocal::WonTaskInsertion insertion = glocal::WonTaskInsertion::Cheapest,
                            bool victim_stays = false, const PlannerLookahead* lookahead = nullptr,
                            std::uint64_t next_plan_id = 0);

}  // namespace glocal_agent
