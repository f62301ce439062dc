#pragma once
// Travel on a mission's grid map (docs/design.md §15, docs/file-formats.md, "Grid maps"): how far
// apart two points are for a robot that keeps to free cells, and where a robot is after driving
// part of the way. Every part of GLocal that needs a distance — the planner's travel table, an
// agent's utility d and cheapest insertion, m_D, the simulated motion — asks this one model, so
// what the planner expects a leg to take is what the robot then drives.
//
// The model. D(c, c') is the shortest 8-connected path between cell centres without corner cutting
// (grid_paths.h): robots drive along the moves between neighbouring centres. A point's *anchors*
// are where it joins that lattice: a centre is its own anchor; a point part-way along a move has
// the move's two ends; any other point of a free cell (never one of a mission's, which stand on
// centres) goes straight to its cell's centre first. Then
//   d(p, q) = |p - q| when p lies in q's cell, else min over anchors a of p, b of q of
//             |p - a| + D(a, b) + |b - q|,
// which is D itself between cell centres (a graph metric: the GA's sketch bound holds) and, for a
// robot stopped part-way along a move, the rest of its way. `toward()` follows the move that
// attains d, so a robot that drives s metres is then exactly d - s from its goal: what the planner
// expects a leg to take is what the robot drives, and it always arrives.
//
// Per goal, the model keeps a *field* (its d from every cell centre, one Dijkstra search); fields
// are cached up to a memory bound and shared by every thread (the cache is behind a mutex).
#include <cstdint>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "glocal_core/grid_map.h"
#include "glocal_core/grid_paths.h"

namespace glocal {

// Where a mission's map comes from, as its `map:` entry names it (docs/file-formats.md).
struct MapSource {
  std::string file;             // as written in the mission (relative to its folder, or absolute)
  std::string path;             // resolved path of the file that was read
  std::string format;           // "movingai" or "map_server"
  double cell_size_m = 1.0;     // movingai: the cell size [m] (map_server: from its YAML)
  Vec2 origin;                  // movingai: world position of the lower-left corner [m]
  double robot_radius_m = 0.0;  // obstacles grow by this much (inflate())
};

class GridTravel {
 public:
  // The d from every cell centre (index GridMap::index) to one goal point [m].
  struct Field {
    Vec2 goal;
    std::vector<double> length;
  };
  using FieldPtr = std::shared_ptr<const Field>;

  // `as_read`: the map as its file gives it; the model runs on it inflated by the robot radius.
  GridTravel(MapSource source, GridMap as_read, std::size_t cache_bytes = std::size_t{256} << 20);

  const MapSource& source() const { return source_; }
  const GridMap& asRead() const { return as_read_; }
  const GridMap& map() const { return map_; }  // inflated: the cells a robot may occupy

  // Centre of the cell holding p (a mission's points stand for their cells' centres).
  Vec2 snap(const Vec2& p) const { return map_.centreOf(map_.cellOf(p)); }
  bool onFreeCell(const Vec2& p) const { return map_.free(map_.cellOf(p)); }
  // Connected free region of p's cell (-1 off the free cells): p can reach q iff they agree.
  int region(const Vec2& p) const;

  FieldPtr fieldTo(const Vec2& goal) const;                        // cached
  double distance(const Vec2& from, const Vec2& to) const;         // [m], kUnreachable without a path
  double distanceVia(const Field& field, const Vec2& from) const;  // d(from, field.goal)
  // A point with its anchors found once, for many distances from it (the travel table).
  struct Place {
    Vec2 at;
    GridCell cell;
    bool free = false;
    std::vector<std::pair<GridCell, double>> anchors;
  };
  Place place(const Vec2& p) const { return {p, map_.cellOf(p), map_.free(map_.cellOf(p)), anchorsOf(p)}; }
  double distanceVia(const Field& field, const Place& from) const;
  // Where a robot at `from` driving to `to` is after `step_m` metres along the way (the goal
  // itself when the step reaches it).
  Vec2 toward(const Vec2& from, const Vec2& to, double step_m) const;
  // The corners of the way toward() drives from `from` to `to`: the end of each straight leg, the
  // goal last (empty when there is no way or from == to).
  std::vector<Vec2> waypoints(const Vec2& from, const Vec2& to) const;

 private:
  struct Leg {  // the first straight stretch of the way to a goal
    Vec2 end;
    bool ends_at_goal = false;
    double rest_m = kNoLeg;  // d from `end` on (0 at the goal)
    static constexpr double kNoLeg = 1e300;
  };
  std::vector<std::pair<GridCell, double>> anchorsOf(const Vec2& p) const;  // (cell, |p - centre|)
  double tolerance(const Vec2& p) const;  // how near a move or centre p counts as on it [m]
  Leg firstLeg(const Field& field, const Vec2& from) const;
  FieldPtr computeField(const Vec2& goal) const;

  MapSource source_;
  GridMap as_read_, map_;
  std::vector<int> region_;  // per cell, -1 for a blocked one
  std::size_t cache_capacity_;
  mutable std::mutex mutex_;
  using Key = std::pair<std::uint64_t, std::uint64_t>;  // the goal's coordinates, bit for bit
  mutable std::list<std::pair<Key, FieldPtr>> recent_;  // most recently used first
  mutable std::map<Key, std::list<std::pair<Key, FieldPtr>>::iterator> cached_;
};

}  // namespace glocal
