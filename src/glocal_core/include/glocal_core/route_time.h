#pragma once
// The one rule of route time (docs/design.md §3, docs/file-formats.md, "Mission": an agent drives (straight, or
// along the map's shortest free path) to each task in turn at v_max and works the task's duration there; a closed tour
// adds the drive back home. Every place that needs a route's time uses these two functions — the travel table the
// planner's routes and the GA are timed with, the environment's m_D, the re-planning problem's ready times — so they
// cannot disagree.
#include <vector>

#include "glocal_core/mission.h"

namespace glocal {

// Driving time from `from` to `to` [s] at `v_max` [m/s]: along the shortest free path of `map`
// (travel.h), in a straight line without one.
double travelTime_s(const GridTravel* map, const Vec2& from, const Vec2& to, double v_max);
inline double travelTime_s(const Vec2& from, const Vec2& to, double v_max) {
  return travelTime_s(nullptr, from, to, v_max);
}

// Whether a route's time includes the drive home after its last task.
enum class WayHome { Excluded, Included };

// Time [s] an agent at `from` needs for the mission tasks of `route` in order. When the first
// task is `current_task`, its `work_done_s` of on-site work is already done. With
// WayHome::Included the drive from the last task to `home` is added.
double remainingRouteTime_s(const Mission& mission, const Vec2& from, const std::vector<int>& route, int current_task,
                            double work_done_s, WayHome way_home, const Vec2& home);

// The mission's destination depot nearest `from` by travel (the first on a tie); null without depots.
const Vec2* nearestDepot(const Mission& mission, const Vec2& from);

// Distance [m] from `from` to the mission's nearest destination depot; 0 when it has none.
double depotDistance_m(const Mission& mission, const Vec2& from);

// Time [s] mission agent `agent` at `from` needs to finish `route` as it executes it: at its own
// speed (Mission::speedOf), then to the nearest depot when the mission has depots (the robots drive
// there at the end, docs/design.md §14; without depots they stay at their last task). For a
// mission without speeds or depots this is remainingRouteTime_s with WayHome::Excluded.
double remainingAgentTime_s(const Mission& mission, int agent, const Vec2& from, const std::vector<int>& route,
                            int current_task, double work_done_s);

}  // namespace glocal
