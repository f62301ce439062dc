#pragma once
// One distance for the whole suite (docs/design.md §15): the straight line (std::hypot) when the
// mission has no map — bit for bit what every earlier version computed — and the shortest free
// path of grid_travel.h when it has one.
#include "glocal_core/mission.h"

namespace glocal {

// [m]; kUnreachable (infinity) when a map leaves no way between the points.
double travelDistance(const GridTravel* map, const Vec2& from, const Vec2& to);
// Where a robot at `from` is after driving `step_m` metres towards `to`, where `distance_m` =
// travelDistance(map, from, to) > step_m (the caller has checked it does not arrive).
Vec2 travelToward(const GridTravel* map, const Vec2& from, const Vec2& to, double step_m, double distance_m);

}  // namespace glocal
