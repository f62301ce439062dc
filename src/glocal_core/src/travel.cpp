#include "glocal_core/travel.h"

#include "glocal_core/grid_travel.h"
#include "glocal_core/route_time.h"

namespace glocal {

double travelDistance(const GridTravel* map, const Vec2& from, const Vec2& to) {
  return map ? map->distance(from, to) : distance(from, to);
}

Vec2 travelToward(const GridTravel* map, const Vec2& from, const Vec2& to, double step_m, double distance_m) {
  if (map) return map->toward(from, to, step_m);
  const double f = step_m / distance_m;
  return {from.x + (to.x - from.x) * f, from.y + (to.y - from.y) * f};
}

std::vector<Vec2> travelWaypoints(const GridTravel* map, const Vec2& from, const Vec2& to) {
  if (map) return map->waypoints(from, to);
  if (from.x == to.x && from.y == to.y) return {};
  return {to};
}

std::vector<Vec2> routeWaypoints(const Mission& mission, const Vec2& from, const std::vector<int>& route) {
  std::vector<Vec2> way{from};
  const auto driveTo = [&](const Vec2& to) {
    for (const Vec2& corner : travelWaypoints(mission.travel(), way.back(), to)) way.push_back(corner);
  };
  for (int task : route) driveTo(mission.tasks[task].position);
  if (const Vec2* depot = nearestDepot(mission, way.back())) driveTo(*depot);
  return way;
}

}  // namespace glocal
