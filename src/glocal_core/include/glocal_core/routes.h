#pragma once
// Route time and makespan (docs/design.md §4–6, README "Mission"): route time = ready time + sum over the route of
// (travel to the next task + its duration) (+ the way home for closed tours); makespan = max.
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

// True when every task appears exactly once and only in routes of capable agents.
bool isFeasible(const PlanningProblem& problem, const std::vector<Route>& routes);

}  // namespace glocal
