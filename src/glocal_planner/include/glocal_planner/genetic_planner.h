#pragma once
// The paper's GA (sections V and VI.B): random feasible initial population, mutation only (no
// crossover), elitism, tournament selection of the other parents, seeded and optionally
// time-limited. Plans a PlanningProblem, so the same code serves the initial plan and re-plans.
// It minimises the problem's objective; with precedence, every child is repaired after its
// mutation (PrecedenceRepair) so the population keeps every pair.
#include <vector>

#include "glocal_core/planning_problem.h"
#include "glocal_core/routes.h"
#include "glocal_planner/ga_params.h"

namespace glocal_planner {

struct PlanResult {
  std::vector<glocal::Route> routes;   // one per planning agent
  double makespan_s = 0.0;             // of `routes` [s]
  double objective = 0.0;              // of `routes` (the makespan for the paper's objective)
  double best_initial_objective = 0.0;  // best individual of the initial population
  int generations = 0;                 // generations actually run
  double wall_time_s = 0.0;            // [s]
};

class GeneticPlanner {
 public:
  // sketch_children false writes and times every child at once and works out each shrink's
  // parent afresh: the plain GA, which the default (agent shrink children kept as sketches until a
  // comparison needs them, each parent's shrink table kept with it) must equal plan for plan.
  explicit GeneticPlanner(GaParams params, bool sketch_children = true);
  // Throws std::invalid_argument for a problem with no agents.
  PlanResult plan(const glocal::PlanningProblem& problem) const;
  const GaParams& params() const { return params_; }

 private:
  GaParams params_;
  bool sketch_children_;
};

}  // namespace glocal_planner
