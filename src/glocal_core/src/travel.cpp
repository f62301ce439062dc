#include "glocal_core/travel.h"

#include "glocal_core/grid_travel.h"

namespace glocal {

double travelDistance(const GridTravel* map, const Vec2& from, const Vec2& to) {
  return map ? map->distance(from, to) : distance(from, to);
}

Vec2 travelToward(const GridTravel* map, const Vec2& from, const Vec2& to, double step_m, double distance_m) {
  if (map) return map->toward(from, to, step_m);
  const double f = step_m / distance_m;
  return {from.x + (to.x - from.x) * f, from.y + (to.y - from.y) * f};
}

}  // namespace glocal
