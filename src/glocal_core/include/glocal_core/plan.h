#pragma once
// A mission-level plan (docs/design.md §4–6, docs/file-formats.md, "Plan": every mission agent's tasks in execution order, plus
// what produced it. Conversion from the planner's PlanningProblem routes lives here too.
#include <cstdint>
#include <string>
#include <vector>

#include "glocal_core/mission.h"
#include "glocal_core/planning_problem.h"
#include "glocal_core/routes.h"

namespace glocal {

struct PlannerInfo {
  int population = 0;
  int generations = 0;          // generations actually run
  std::uint64_t seed = 0;
  double wall_time_s = 0.0;     // [s]
  std::string mode = "paper";
};

struct Plan {
  std::string mission;
  double makespan_s = 0.0;      // [s], evaluated by glocal_core
  // The problem's objective (docs/design.md §14): the makespan for the paper's, else
  // makespan_weight * makespan + sum_weight * sum of the route times. YAML `objective`, written
  // only when the mission's objective is not the paper's.
  double objective = 0.0;
  PlannerInfo planner;
  // assignments[a] = mission task indices of mission agent a, in execution order.
  std::vector<std::vector<int>> assignments;
};

// Mission-level plan from planning routes (fixed in-progress tasks put first). Makespan is
// re-evaluated here, not trusted from the caller.
Plan planFromRoutes(const Mission& mission, const PlanningProblem& problem,
                    const std::vector<Route>& routes, const PlannerInfo& info);

// Makespan of a mission-level plan executed from the very start of the mission [s].
double planMakespan(const Mission& mission, const Plan& plan);

std::string planToYaml(const Mission& mission, const Plan& plan);
void savePlan(const Mission& mission, const Plan& plan, const std::string& path);
// Loads a plan file for `mission`; MissionError on unknown agents/tasks, repeats, missing tasks
// or a task given to an agent without its capability.
Plan loadPlan(const Mission& mission, const std::string& path);

}  // namespace glocal
