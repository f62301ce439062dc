#include "glocal_core/routes.h"

#include <algorithm>

namespace glocal {

double routeTime(const PlanningProblem& problem, const TravelTable& table, int agent, const int* tasks,
                 std::size_t count) {
  double time = problem.agents[agent].ready_time_s;
  int at = table.startNode(agent);
  for (std::size_t i = 0; i < count; ++i) {
    const int t = tasks[i];
    time += table.time(agent, at, t) + problem.tasks[t].duration_s;
    at = t;
  }
  return time + table.endTime(agent, at);
}

double routeTime(const PlanningProblem& problem, const TravelTable& table, int agent, const Route& route) {
  return routeTime(problem, table, agent, route.data(), route.size());
}

double makespan(const PlanningProblem& problem, const TravelTable& table, const std::vector<Route>& routes) {
  double worst = 0.0;
  for (std::size_t a = 0; a < routes.size(); ++a) {
    worst = std::max(worst, routeTime(problem, table, static_cast<int>(a), routes[a]));
  }
  return worst;
}

double objectiveOf(const PlanningProblem& problem, double makespan_s, double sum_s) {
  // Exactly the makespan for the paper's objective (no rounding through the weights).
  if (problem.makespan_weight == 1.0 && problem.sum_weight == 0.0) return makespan_s;
  return problem.makespan_weight * makespan_s + problem.sum_weight * sum_s;
}

RouteScore score(const PlanningProblem& problem, const TravelTable& table, const std::vector<Route>& routes) {
  RouteScore s;
  for (std::size_t a = 0; a < problem.agents.size(); ++a) {
    static const Route kEmpty;
    const double t = routeTime(problem, table, static_cast<int>(a), a < routes.size() ? routes[a] : kEmpty);
    s.makespan_s = std::max(s.makespan_s, t);
    s.sum_s += t;
  }
  s.objective = objectiveOf(problem, s.makespan_s, s.sum_s);
  return s;
}

bool isFeasible(const PlanningProblem& problem, const std::vector<Route>& routes) {
  if (routes.size() != problem.agents.size()) return false;
  std::vector<int> seen(problem.tasks.size(), 0);
  for (std::size_t a = 0; a < routes.size(); ++a) {
    for (int t : routes[a]) {
      if (t < 0 || t >= static_cast<int>(problem.tasks.size())) return false;
      if (seen[t]++) return false;
      if (!canDo(problem.agents[a].capabilities, problem.tasks[t].capability)) return false;
    }
  }
  return std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; });
}

}  // namespace glocal
