#include "glocal_planner/evaluator.h"

#include <algorithm>

namespace glocal_planner {

Evaluator::Evaluator(const glocal::PlanningProblem& problem)
    : problem_(problem), table_(problem), codec_(static_cast<int>(problem.tasks.size())) {
  for (const auto& t : problem.tasks) durations_.push_back(t.duration_s);
  for (std::size_t a = 0; a < problem.agents.size(); ++a) {
    idle_floor_ = std::max(idle_floor_, glocal::routeTime(problem, table_, static_cast<int>(a), nullptr, 0));
  }
}

double Evaluator::makespan(const Genes& genes) const {
  const bool closed = problem_.return_to_start;
  double worst = idle_floor_;
  double time = 0.0;
  int agent = -1;
  int at = 0;
  auto finish = [&]() {
    if (agent < 0) return;
    if (closed) time += table_.time(at, table_.homeNode(agent));
    worst = std::max(worst, time);
  };
  for (int g : genes) {
    if (codec_.isAgent(g)) {
      finish();
      agent = codec_.agentOf(g);
      time = problem_.agents[agent].ready_time_s;
      at = table_.startNode(agent);
    } else {
      time += table_.time(at, g) + durations_[g];
      at = g;
    }
  }
  finish();
  return worst;
}

}  // namespace glocal_planner
