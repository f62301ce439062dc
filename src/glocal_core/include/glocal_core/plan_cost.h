#pragma once
// The objective of a plan straight from the mission model (docs/design.md §14), with none of the
// planner's tables: the reference the planner's own evaluation and the benchmark are checked
// against. Route time of agent k: from its start at its own speed (Mission::speedOf), through its
// tasks in order (travel, then the task's duration), then to the nearest destination depot when
// the mission has depots (also for an empty route), else back to its start when return_to_start.
// Objective = makespan * objective.makespan + (sum of the route times) * objective.sum.
#include <utility>
#include <vector>

#include "glocal_core/mission.h"

namespace glocal {

struct PlanCost {
  std::vector<double> route_s;  // per mission agent [s]
  double makespan_s = 0.0;
  double sum_s = 0.0;
  double objective = 0.0;
};

// `routes`: per mission agent, mission task indices in execution order.
PlanCost planCost(const Mission& mission, const std::vector<std::vector<int>>& routes);

// Time [s] of one route of agent `agent` (as above).
double routeCost_s(const Mission& mission, int agent, const std::vector<int>& route);

// The precedence pairs (task, successor) a plan breaks: not on the same agent, or out of order.
std::vector<std::pair<int, int>> precedenceViolations(const Mission& mission, const std::vector<std::vector<int>>& routes);

}  // namespace glocal
