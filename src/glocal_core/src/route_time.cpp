#include "glocal_core/route_time.h"

#include <algorithm>
#include <limits>

#include "glocal_core/travel.h"

namespace glocal {

double travelTime_s(const GridTravel* map, const Vec2& from, const Vec2& to, double v_max) {
  return travelDistance(map, from, to) / v_max;
}

double remainingRouteTime_s(const Mission& mission, const Vec2& from, const std::vector<int>& route, int current_task,
                            double work_done_s, WayHome way_home, const Vec2& home) {
  double time = 0.0;
  Vec2 at = from;
  bool first = true;
  for (int task : route) {
    const Task& t = mission.tasks[task];
    time += travelTime_s(mission.travel(), at, t.position, mission.v_max) + t.duration_s;
    if (first && task == current_task) time -= std::min(work_done_s, t.duration_s);
    first = false;
    at = t.position;
  }
  if (way_home == WayHome::Included) time += travelTime_s(mission.travel(), at, home, mission.v_max);
  return time;
}

const Vec2* nearestDepot(const Mission& mission, const Vec2& from) {
  const Vec2* nearest = nullptr;
  double nearest_m = 0.0;
  for (const Vec2& d : mission.depots) {
    const double m = travelDistance(mission.travel(), from, d);
    if (!nearest || m < nearest_m) {
      nearest = &d;
      nearest_m = m;
    }
  }
  return nearest;
}

double depotDistance_m(const Mission& mission, const Vec2& from) {
  if (mission.depots.empty()) return 0.0;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Vec2& d : mission.depots) nearest = std::min(nearest, travelDistance(mission.travel(), from, d));
  return nearest;
}

double remainingAgentTime_s(const Mission& mission, int agent, const Vec2& from, const std::vector<int>& route,
                            int current_task, double work_done_s) {
  const double speed = mission.speedOf(agent);
  double time = 0.0;
  Vec2 at = from;
  bool first = true;
  for (int task : route) {
    const Task& t = mission.tasks[task];
    time += travelTime_s(mission.travel(), at, t.position, speed) + t.duration_s;
    if (first && task == current_task) time -= std::min(work_done_s, t.duration_s);
    first = false;
    at = t.position;
  }
  if (!mission.depots.empty()) time += depotDistance_m(mission, at) / speed;
  return time;
}

}  // namespace glocal
