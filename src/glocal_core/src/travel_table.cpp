#include "glocal_core/travel_table.h"

#include "glocal_core/route_time.h"

namespace glocal {

TravelTable::TravelTable(const PlanningProblem& problem)
    : task_count_(static_cast<int>(problem.tasks.size())),
      agent_count_(static_cast<int>(problem.agents.size())),
      nodes_(problem.tasks.size() + 2 * problem.agents.size()) {
  std::vector<Vec2> where;
  where.reserve(nodes_);
  for (const auto& t : problem.tasks) where.push_back(t.position);
  for (const auto& a : problem.agents) where.push_back(a.start);
  for (const auto& a : problem.agents) where.push_back(a.home);
  times_.resize(nodes_ * nodes_);
  for (std::size_t i = 0; i < nodes_; ++i) {
    for (std::size_t j = 0; j < nodes_; ++j) times_[i * nodes_ + j] = travelTime_s(where[i], where[j], problem.v_max);
  }
}

}  // namespace glocal
