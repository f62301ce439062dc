#pragma once
// Route time and makespan (docs/design.md §4–6, docs/file-formats.md, "Mission": route time = ready time + sum over the route of
// (travel to the next task at the agent's speed + its duration) + the drive at the end (to the nearest depot when the
// problem has depots, else home for closed tours); makespan = max; the objective weighs makespan and sum (§14).
#include <vector>

#include "glocal_core/planning_problem.h"
#include "glocal_core/travel_table.h"

namespace glocal {

// Tasks of one agent as planning-task indices, in execution order.
using Route = std::vector<int>;

double routeTime(const PlanningProblem& problem, const TravelTable& table, int agent,
                 const int* tasks, std::size_t count);
double routeTime(const PlanningProblem& problem, const TravelTable& table, int agent,
                 const Route& route);

// One route per planning agent.
double makespan(const PlanningProblem& problem, const TravelTable& table,
                const std::vector<Route>& routes);

struct RouteScore {
  double makespan_s = 0.0;
  double sum_s = 0.0;       // of every planning agent's route time [s]
  double objective = 0.0;   // makespan_weight * makespan + sum_weight * sum
};
RouteScore score(const PlanningProblem& problem, const TravelTable& table, const std::vector<Route>& routes);
// The objective of route times (one per planning agent).
double objectiveOf(const PlanningProblem& problem, double makespan_s, double sum_s);

// True when every task appears exactly once and only in routes of capable agents.
bool isFeasible(const PlanningProblem& problem, const std::vector<Route>& routes);

}  // namespace glocal
