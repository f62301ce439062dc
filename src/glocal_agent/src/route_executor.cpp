#include "glocal_agent/route_executor.h"

#include <cmath>

#include <algorithm>
#include <limits>

#include "glocal_core/route_time.h"
#include "glocal_core/travel.h"

namespace glocal_agent {

RouteExecutor::RouteExecutor(const glocal::Mission& mission, glocal::Vec2 start, double speed)
    : mission_(mission), home_(start), position_(start), speed_(speed > 0.0 ? speed : mission.v_max) {}

void RouteExecutor::setRoute(const std::vector<int>& tasks) {
  const int current = currentTask();
  route_.assign(tasks.begin(), tasks.end());
  if (currentTask() != current) work_done_s_ = 0.0;
}

void RouteExecutor::clear() {
  route_.clear();
  work_done_s_ = 0.0;
}

double RouteExecutor::insertionCost(std::size_t k, const glocal::Vec2& p) const {
  const glocal::Vec2& before = k == 0 ? position_ : mission_.tasks[route_[k - 1]].position;
  double cost = glocal::travelDistance(mission_.travel(), before, p);
  if (k < route_.size()) {
    const glocal::Vec2& after = mission_.tasks[route_[k]].position;
    cost +=
        glocal::travelDistance(mission_.travel(), p, after) - glocal::travelDistance(mission_.travel(), before, after);
  } else if (!mission_.depots.empty()) {
    cost += glocal::depotDistance_m(mission_, p) - glocal::depotDistance_m(mission_, before);  // the drive to the depot moves
  } else if (mission_.return_to_start) {
    cost += glocal::travelDistance(mission_.travel(), p, home_) -
            glocal::travelDistance(mission_.travel(), before, home_);  // the closing leg moves
  }
  return cost;
}

std::size_t RouteExecutor::cheapestPosition(std::size_t first, int task, std::size_t last) const {
  double best_cost = std::numeric_limits<double>::infinity();
  last = std::min(last, route_.size());
  std::size_t best_at = last;
  const glocal::Vec2& p = mission_.tasks[task].position;
  for (std::size_t k = first; k <= last; ++k) {
    const double cost = insertionCost(k, p);
    if (cost < best_cost) {
      best_cost = cost;
      best_at = k;
    }
  }
  return best_at;
}

void RouteExecutor::insertCheapest(int task) {
  if (std::find(route_.begin(), route_.end(), task) != route_.end()) return;
  // Position k means "before route_[k]"; k = 0 is not allowed once work on route_[0] has begun.
  const std::size_t first = work_done_s_ > 0.0 ? 1 : 0;
  route_.insert(route_.begin() + static_cast<long>(cheapestPosition(first, task, route_.size())), task);
}

void RouteExecutor::append(const std::vector<int>& tasks) {
  const bool any_present = std::any_of(tasks.begin(), tasks.end(), [&](int task) {
    return std::find(route_.begin(), route_.end(), task) != route_.end();
  });
  if (any_present) return insertInOrder(tasks);
  route_.insert(route_.end(), tasks.begin(), tasks.end());
}

void RouteExecutor::take(const std::vector<int>& unit, glocal::WonTaskInsertion rule) {
  if (rule == glocal::WonTaskInsertion::Append) return append(unit);
  if (unit.size() == 1) return insertCheapest(unit.front());
  if (!unit.empty()) insertInOrder(unit);
}

void RouteExecutor::insertInOrder(const std::vector<int>& tasks) {
  // Each task goes after the one before it and before the next one already in the route, so the
  // route ends up with all of them in this order.
  std::size_t first = work_done_s_ > 0.0 ? 1 : 0;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const auto present = std::find(route_.begin(), route_.end(), tasks[i]);
    if (present != route_.end()) {
      first = std::max(first, static_cast<std::size_t>(present - route_.begin()) + 1);
      continue;
    }
    std::size_t last = route_.size();
    for (std::size_t j = i + 1; j < tasks.size() && last == route_.size(); ++j) {
      const auto later = std::find(route_.begin(), route_.end(), tasks[j]);
      if (later != route_.end()) last = static_cast<std::size_t>(later - route_.begin());
    }
    const std::size_t at = cheapestPosition(first, tasks[i], std::max(first, last));
    route_.insert(route_.begin() + static_cast<long>(at), tasks[i]);
    first = at + 1;
  }
}

bool RouteExecutor::arrived() const {
  return route_.empty() && (mission_.depots.empty() || glocal::depotDistance_m(mission_, position_) <= 1e-9);
}

void RouteExecutor::dropCompleted(const std::vector<bool>& completed) {
  const int current = currentTask();
  route_.erase(std::remove_if(route_.begin(), route_.end(), [&](int t) { return completed[t]; }), route_.end());
  if (currentTask() != current) work_done_s_ = 0.0;
}

std::vector<int> RouteExecutor::advance(double dt_s, bool to_depot) {
  std::vector<int> done;
  double budget = dt_s;
  // Tolerance against floating-point crumbs: a leg that needs less than this is done.
  constexpr double kEps = 1e-9;
  while (!route_.empty() && budget > kEps) {
    const glocal::Task& task = mission_.tasks[route_.front()];
    const double to_go = glocal::travelDistance(mission_.travel(), position_, task.position);
    if (to_go > kEps) {
      const double travel = to_go / speed_;
      if (travel > budget) {
        position_ = glocal::travelToward(mission_.travel(), position_, task.position, budget * speed_, to_go);
        budget = 0.0;
        break;
      }
      position_ = task.position;
      budget -= travel;
    }
    const double work_left = task.duration_s - work_done_s_;
    if (work_left > budget + kEps) {
      work_done_s_ += budget;
      budget = 0.0;
      break;
    }
    budget -= std::max(0.0, work_left);
    done.push_back(route_.front());
    route_.pop_front();
    work_done_s_ = 0.0;
  }
  if (to_depot && route_.empty() && !mission_.depots.empty() && budget > kEps) driveToDepot(budget);
  return done;
}

void RouteExecutor::driveToDepot(double budget_s) {
  const glocal::Vec2* nearest = glocal::nearestDepot(mission_, position_);
  const double to_go = glocal::travelDistance(mission_.travel(), position_, *nearest);
  if (to_go <= budget_s * speed_) {
    position_ = *nearest;
    return;
  }
  position_ = glocal::travelToward(mission_.travel(), position_, *nearest, budget_s * speed_, to_go);
}

bool samePlace(const std::optional<glocal::Vec2>& a, const glocal::Vec2& b) {
  constexpr double kSame = 1e-6;  // [m]
  return a && std::hypot(a->x - b.x, a->y - b.y) <= kSame;
}

NavigatedStep RouteExecutor::advanceNavigated(double dt_s, const NavigationSample& nav, bool to_depot) {
  NavigatedStep step;
  position_ = nav.pose;
  double budget = dt_s;
  constexpr double kEps = 1e-9;
  while (!route_.empty()) {
    const glocal::Task& task = mission_.tasks[route_.front()];
    if (samePlace(nav.failed, task.position)) {
      step.blocked.push_back(route_.front());
      route_.pop_front();
      work_done_s_ = 0.0;
      continue;
    }
    step.goal = task.position;
    if (!samePlace(nav.reached, task.position)) return step;  // still driving there
    const double work_left = task.duration_s - work_done_s_;
    if (work_left > budget + kEps) {
      work_done_s_ += budget;
      return step;
    }
    budget = std::max(0.0, budget - std::max(0.0, work_left));
    step.done.push_back(route_.front());
    route_.pop_front();
    work_done_s_ = 0.0;
    step.goal.reset();
  }
  if (to_depot && !mission_.depots.empty()) {
    const glocal::Vec2* nearest = glocal::nearestDepot(mission_, position_);
    // Its goal there succeeded: it is at the depot, within the navigation's goal tolerance.
    if (samePlace(nav.reached, *nearest))
      position_ = *nearest;
    else
      step.goal = *nearest;
  }
  return step;
}

}  // namespace glocal_agent
