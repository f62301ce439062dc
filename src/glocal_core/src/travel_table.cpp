#include "glocal_core/travel_table.h"

#include <algorithm>
#include <limits>

#include "glocal_core/grid_travel.h"
#include "glocal_core/route_time.h"

namespace glocal {

TravelTable::TravelTable(const PlanningProblem& problem)
    : task_count_(static_cast<int>(problem.tasks.size())),
      agent_count_(static_cast<int>(problem.agents.size())),
      nodes_(problem.tasks.size() + 2 * problem.agents.size()),
      has_depots_(!problem.depots.empty()),
      return_to_start_(problem.return_to_start) {
  std::vector<Vec2> where;
  where.reserve(nodes_);
  for (const auto& t : problem.tasks) where.push_back(t.position);
  for (const auto& a : problem.agents) where.push_back(a.start);
  for (const auto& a : problem.agents) where.push_back(a.home);
  times_.resize(nodes_ * nodes_);
  depot_times_.assign(nodes_, 0.0);
  if (problem.map) {
    fillFromMap(*problem.map, where, problem);
  } else {
    for (std::size_t i = 0; i < nodes_; ++i) {
      for (std::size_t j = 0; j < nodes_; ++j) times_[i * nodes_ + j] = travelTime_s(where[i], where[j], problem.v_max);
    }
    if (has_depots_) {
      for (std::size_t i = 0; i < nodes_; ++i) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Vec2& d : problem.depots) nearest = std::min(nearest, travelTime_s(where[i], d, problem.v_max));
        depot_times_[i] = nearest;
      }
    }
  }
  for (std::size_t a = 0; a < problem.agents.size(); ++a) {
    const double speed = problem.speedOf(static_cast<int>(a));
    slowness_.push_back(speed == problem.v_max ? 1.0 : problem.v_max / speed);
    uniform_speed_ = uniform_speed_ && slowness_.back() == 1.0;
  }
}

// Column by column: one field per distinct goal (GridTravel caches them across re-plans), read at
// every node; the same d as travelDistance(), without asking the cache n^2 times.
void TravelTable::fillFromMap(const GridTravel& map, const std::vector<Vec2>& where, const PlanningProblem& problem) {
  std::vector<GridTravel::Place> places;
  for (const Vec2& p : where) places.push_back(map.place(p));
  for (std::size_t j = 0; j < nodes_; ++j) {
    const GridTravel::FieldPtr field = map.fieldTo(where[j]);
    for (std::size_t i = 0; i < nodes_; ++i)
      times_[i * nodes_ + j] = map.distanceVia(*field, places[i]) / problem.v_max;
  }
  if (!has_depots_) return;
  std::fill(depot_times_.begin(), depot_times_.end(), std::numeric_limits<double>::infinity());
  for (const Vec2& d : problem.depots) {
    const GridTravel::FieldPtr field = map.fieldTo(d);
    for (std::size_t i = 0; i < nodes_; ++i)
      depot_times_[i] = std::min(depot_times_[i], map.distanceVia(*field, places[i]) / problem.v_max);
  }
}

}  // namespace glocal
