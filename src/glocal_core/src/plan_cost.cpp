#include "glocal_core/plan_cost.h"

#include <algorithm>

#include "glocal_core/route_time.h"
#include "glocal_core/travel.h"

namespace glocal {

double routeCost_s(const Mission& mission, int agent, const std::vector<int>& route) {
  const double speed = mission.speedOf(agent);
  const Vec2 start = mission.agents[agent].position;
  Vec2 at = start;
  double time = 0.0;
  for (int t : route) {
    time += travelDistance(mission.travel(), at, mission.tasks[t].position) / speed + mission.tasks[t].duration_s;
    at = mission.tasks[t].position;
  }
  if (!mission.depots.empty()) {
    time += depotDistance_m(mission, at) / speed;
  } else if (mission.return_to_start) {
    time += travelDistance(mission.travel(), at, start) / speed;
  }
  return time;
}

PlanCost planCost(const Mission& mission, const std::vector<std::vector<int>>& routes) {
  PlanCost cost;
  for (std::size_t a = 0; a < mission.agents.size(); ++a) {
    static const std::vector<int> kEmpty;
    const double t = routeCost_s(mission, static_cast<int>(a), a < routes.size() ? routes[a] : kEmpty);
    cost.route_s.push_back(t);
    cost.makespan_s = std::max(cost.makespan_s, t);
    cost.sum_s += t;
  }
  cost.objective = cost.makespan_s * mission.objective.makespan + cost.sum_s * mission.objective.sum;
  return cost;
}

std::vector<std::pair<int, int>> precedenceViolations(const Mission& mission, const std::vector<std::vector<int>>& routes) {
  // Where each task is: (agent, position in its route); -1 when in no route.
  std::vector<std::pair<int, int>> where(mission.tasks.size(), {-1, -1});
  for (std::size_t a = 0; a < routes.size(); ++a) {
    for (std::size_t i = 0; i < routes[a].size(); ++i) where[routes[a][i]] = {static_cast<int>(a), static_cast<int>(i)};
  }
  std::vector<std::pair<int, int>> broken;
  for (std::size_t t = 0; t < mission.tasks.size(); ++t) {
    for (int s : mission.tasks[t].before) {
      const auto& a = where[t];
      const auto& b = where[s];
      if (a.first < 0 || a.first != b.first || a.second >= b.second) broken.emplace_back(static_cast<int>(t), s);
    }
  }
  return broken;
}

}  // namespace glocal
