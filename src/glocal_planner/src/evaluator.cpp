#include "glocal_planner/evaluator.h"

#include <algorithm>

namespace glocal_planner {

Evaluator::Evaluator(const glocal::PlanningProblem& problem)
    : problem_(problem),
      table_(problem),
      codec_(static_cast<int>(problem.tasks.size())),
      nodes_(problem.tasks.size() + problem.agents.size()) {
  const std::size_t n = problem.tasks.size();
  const std::size_t m = problem.agents.size();
  // Rows: tasks 0..n-1, then agent starts n..n+m-1 (the nodes a leg can start from).
  leg_.resize(nodes_ * n);
  home_leg_.resize(nodes_ * m);
  for (std::size_t from = 0; from < nodes_; ++from) {
    const int node = from < n ? static_cast<int>(from) : table_.startNode(static_cast<int>(from - n));
    for (std::size_t t = 0; t < n; ++t) leg_[from * n + t] = table_.time(node, static_cast<int>(t)) + problem.tasks[t].duration_s;
    for (std::size_t a = 0; a < m; ++a) home_leg_[from * m + a] = table_.time(node, table_.homeNode(static_cast<int>(a)));
  }
  for (std::size_t a = 0; a < m; ++a) {
    idle_floor_ = std::max(idle_floor_, glocal::routeTime(problem, table_, static_cast<int>(a), nullptr, 0));
  }
}

double Evaluator::makespan(const Genes& genes) const {
  const bool closed = problem_.return_to_start;
  const std::size_t n = problem_.tasks.size();
  const std::size_t m = problem_.agents.size();
  const double* leg = leg_.data();
  double worst = idle_floor_;
  double time = 0.0;
  int agent = -1;
  std::size_t at = 0;  // row of leg_: a task, or n + agent for its start
  for (int g : genes) {
    if (codec_.isAgent(g)) {
      if (agent >= 0) {
        if (closed) time += home_leg_[at * m + agent];
        worst = std::max(worst, time);
      }
      agent = codec_.agentOf(g);
      time = problem_.agents[agent].ready_time_s;
      at = n + static_cast<std::size_t>(agent);
    } else {
      time += leg[at * n + static_cast<std::size_t>(g)];
      at = static_cast<std::size_t>(g);
    }
  }
  if (agent >= 0) {
    if (closed) time += home_leg_[at * m + agent];
    worst = std::max(worst, time);
  }
  return worst;
}

}  // namespace glocal_planner
