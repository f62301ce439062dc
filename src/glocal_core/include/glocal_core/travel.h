#pragma once
// One distance for the whole suite (docs/design.md §15): the straight line (std::hypot) when the
// mission has no map — bit for bit what every earlier version computed — and the shortest free
// path of grid_travel.h when it has one.
#include <vector>

#include "glocal_core/mission.h"

namespace glocal {

// [m]; kUnreachable (infinity) when a map leaves no way between the points.
double travelDistance(const GridTravel* map, const Vec2& from, const Vec2& to);
// Where a robot at `from` is after driving `step_m` metres towards `to`, where `distance_m` =
// travelDistance(map, from, to) > step_m (the caller has checked it does not arrive).
Vec2 travelToward(const GridTravel* map, const Vec2& from, const Vec2& to, double step_m, double distance_m);

// The corners of the way from `from` to `to`, `to` last: just `to` in the open plane; on a map the
// turns of the free path the robot drives (GridTravel::waypoints). Empty when from == to.
std::vector<Vec2> travelWaypoints(const GridTravel* map, const Vec2& from, const Vec2& to);

// The way a robot at `from` drives through `route` (mission task indices, in order), then — with
// the mission's depots — on to the depot nearest its last stop: `from` first, then every corner.
std::vector<Vec2> routeWaypoints(const Mission& mission, const Vec2& from, const std::vector<int>& route);

}  // namespace glocal
