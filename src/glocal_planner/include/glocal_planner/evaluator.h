#pragma once
// Makespan of a chromosome straight from its genes: one pass, table look-ups, no allocation.
#include "glocal_core/planning_problem.h"
#include "glocal_core/travel_table.h"
#include "glocal_planner/chromosome.h"

namespace glocal_planner {

class Evaluator {
 public:
  explicit Evaluator(const glocal::PlanningProblem& problem);

  double makespan(const Genes& genes) const;

 private:
  const glocal::PlanningProblem& problem_;
  glocal::TravelTable table_;
  GeneCodec codec_;
  std::size_t nodes_;
  // leg_[from * nodes_ + task] = travel time from `from` to `task` + the task's duration: one
  // look-up per gene. Summed exactly as travel + duration, so results stay bit-identical.
  std::vector<double> leg_;
  std::vector<double> home_leg_;  // leg_ to agent a's home, per (task or start node, agent)
  // Largest route time of any agent with no free tasks (task in progress, or the way home).
  // An agent's route time never drops below its empty-route time (triangle inequality), so agents
  // missing from the chromosome are covered by this floor.
  double idle_floor_ = 0.0;
};

}  // namespace glocal_planner
