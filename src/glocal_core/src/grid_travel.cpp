#include "glocal_core/grid_travel.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <limits>

namespace glocal {

namespace {

double between(const Vec2& a, const Vec2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::uint64_t bits(double v) {
  std::uint64_t out = 0;
  std::memcpy(&out, &v, sizeof out);
  return out;
}

// Connected free regions under the moves of grid_paths.h (freeStep).
std::vector<int> labelRegions(const GridMap& map) {
  std::vector<int> region(map.blocked.size(), -1);
  int next = 0;
  std::deque<GridCell> open;
  for (int row = 0; row < map.height; ++row) {
    for (int col = 0; col < map.width; ++col) {
      if (!map.free({col, row}) || region[map.index({col, row})] >= 0) continue;
      region[map.index({col, row})] = next;
      open.push_back({col, row});
      while (!open.empty()) {
        const GridCell c = open.front();
        open.pop_front();
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            const GridCell n{c.col + dc, c.row + dr};
            if (!freeStep(map, c, dc, dr) || region[map.index(n)] >= 0) continue;
            region[map.index(n)] = next;
            open.push_back(n);
          }
        }
      }
      ++next;
    }
  }
  return region;
}

}  // namespace

GridTravel::GridTravel(MapSource source, GridMap as_read, std::size_t cache_bytes)
    : source_(std::move(source)), as_read_(std::move(as_read)), map_(inflate(as_read_, source_.robot_radius_m)) {
  region_ = labelRegions(map_);
  const std::size_t field_bytes = std::max<std::size_t>(1, map_.blocked.size() * sizeof(double));
  cache_capacity_ = std::max<std::size_t>(2, cache_bytes / field_bytes);
}

int GridTravel::region(const Vec2& p) const {
  const GridCell c = map_.cellOf(p);
  return map_.free(c) ? region_[map_.index(c)] : -1;
}

// Rounding grows with the coordinates (a map_server origin may be a UTM position): a few ulps of
// them on top of 1e-9 cell.
double GridTravel::tolerance(const Vec2& p) const {
  return 1e-9 * map_.resolution +
         16.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(p.x), std::abs(p.y));
}

// A point stands on the lattice of moves between cell centres (a robot that started on a centre
// and drove only by toward() always does) or off it (anywhere else in a free cell):
//  - on a centre c: {c, 0};
//  - part-way along a move c -> n (within 1e-9 cells of the segment): {c, |p - c|}, {n, |p - n|};
//  - off the lattice: its own cell's centre, reached straight inside the cell.
// No other anchor: a robot on a move goes on (or back) along it, never cuts across, so d is the
// 8-connected path length the issue asks for and a robot loses exactly what it drives.
std::vector<std::pair<GridCell, double>> GridTravel::anchorsOf(const Vec2& p) const {
  std::vector<std::pair<GridCell, double>> anchors;
  const GridCell own = map_.cellOf(p);
  if (!map_.free(own)) return anchors;
  const double tolerance = this->tolerance(p);
  const Vec2 centre = map_.centreOf(own);
  const double to_centre = between(p, centre);
  if (to_centre <= tolerance) return {{own, to_centre}};
  // A move through p's cell: from its centre to a neighbour, or (through a corner of the cell) the
  // diagonal of a free 2 x 2 block that does not touch its centre. A corner lies on both diagonals
  // of its block: the ends of both are anchors (turning there is never shorter than the lattice).
  const auto onMove = [&](const GridCell& a, const GridCell& b) {
    if (!freeMove(map_, a, b)) return;
    const Vec2 ca = map_.centreOf(a), cb = map_.centreOf(b);
    const double vx = cb.x - ca.x, vy = cb.y - ca.y;
    const double t = ((p.x - ca.x) * vx + (p.y - ca.y) * vy) / (vx * vx + vy * vy);
    if (t < 0.0 || t > 1.0 || std::abs((p.x - ca.x) * vy - (p.y - ca.y) * vx) / std::hypot(vx, vy) > tolerance) return;
    for (const GridCell& end : {a, b}) {
      bool known = false;
      for (const auto& anchor : anchors) known = known || anchor.first == end;
      if (!known) anchors.emplace_back(end, between(p, map_.centreOf(end)));
    }
  };
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      if (dr != 0 || dc != 0) onMove(own, {own.col + dc, own.row + dr});
    }
  }
  for (int dr : {-1, 1}) {
    for (int dc : {-1, 1}) onMove({own.col + dc, own.row}, {own.col, own.row + dr});
  }
  if (!anchors.empty()) return anchors;
  return {{own, to_centre}};
}

GridTravel::FieldPtr GridTravel::computeField(const Vec2& goal) const {
  auto field = std::make_shared<Field>();
  field->goal = goal;
  field->length = pathLengthsFrom(map_, anchorsOf(goal));
  return field;
}

GridTravel::FieldPtr GridTravel::fieldTo(const Vec2& goal) const {
  const Key key{bits(goal.x), bits(goal.y)};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto hit = cached_.find(key);
    if (hit != cached_.end()) {
      recent_.splice(recent_.begin(), recent_, hit->second);
      return hit->second->second;
    }
  }
  FieldPtr field = computeField(goal);  // outside the lock: a search takes milliseconds
  std::lock_guard<std::mutex> lock(mutex_);
  if (cached_.count(key)) return field;  // another thread was quicker: same values
  recent_.emplace_front(key, field);
  cached_[key] = recent_.begin();
  while (recent_.size() > cache_capacity_) {
    cached_.erase(recent_.back().first);
    recent_.pop_back();
  }
  return field;
}

GridTravel::Leg GridTravel::firstLeg(const Field& field, const Vec2& from) const {
  Leg best;
  double best_total = Leg::kNoLeg;
  const GridCell own = map_.cellOf(from);
  if (own == map_.cellOf(field.goal)) {
    best = Leg{field.goal, true, 0.0};
    best_total = between(from, field.goal);
  }
  const auto consider = [&](const GridCell& cell, const Vec2& end) {
    const double rest = field.length[map_.index(cell)];
    const double total = between(from, end) + rest;
    if (rest != kUnreachable && total < best_total) {
      best = Leg{end, false, rest};
      best_total = total;
    }
  };
  const auto anchors = anchorsOf(from);
  if (anchors.size() == 1 && anchors.front().first == own && anchors.front().second <= tolerance(from)) {
    // On a centre: the way goes on to the best neighbour, or straight to a goal part-way along
    // one of this centre's moves (a goal off the centres: no mission point, but a robot's).
    const auto goal_anchors = anchorsOf(field.goal);
    const bool goal_on_own_move = goal_anchors.size() > 1 && std::any_of(goal_anchors.begin(), goal_anchors.end(),
                                                                         [&](const auto& a) { return a.first == own; });
    if (goal_on_own_move && between(from, field.goal) < best_total) {
      best = Leg{field.goal, true, 0.0};
      best_total = between(from, field.goal);
    }
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const GridCell n{own.col + dc, own.row + dr};
        if ((dr != 0 || dc != 0) && freeMove(map_, own, n)) consider(n, map_.centreOf(n));
      }
    }
    return best;
  }
  for (const auto& anchor : anchors) consider(anchor.first, map_.centreOf(anchor.first));
  return best;
}

double GridTravel::distanceVia(const Field& field, const Vec2& from) const { return distanceVia(field, place(from)); }

double GridTravel::distanceVia(const Field& field, const Place& from) const {
  if (from.at.x == field.goal.x && from.at.y == field.goal.y) return 0.0;
  // In the goal's cell the rest is straight (for a goal on a centre, what the anchors give too).
  if (from.free && from.cell == map_.cellOf(field.goal)) return between(from.at, field.goal);
  double best = kUnreachable;
  for (const auto& [cell, length] : from.anchors) best = std::min(best, length + field.length[map_.index(cell)]);
  return best;
}

double GridTravel::distance(const Vec2& from, const Vec2& to) const {
  if (from.x == to.x && from.y == to.y) return 0.0;
  const int r = region(from);
  if (r < 0 || r != region(to)) return kUnreachable;
  return distanceVia(*fieldTo(to), from);
}

Vec2 GridTravel::toward(const Vec2& from, const Vec2& to, double step_m) const {
  const FieldPtr field = fieldTo(to);
  Vec2 at = from;
  double left = step_m;
  // Every leg but the last ends on a cell centre or the goal, and a leg from a centre is at least a
  // cell long, so the loop ends; the bound only guards against a map edited under a robot.
  const double cells = step_m / map_.resolution;
  const int bound = 8 + static_cast<int>(std::min(2.0 * cells, 1e7));
  for (int i = 0; i < bound && left > 0.0; ++i) {
    if (at.x == to.x && at.y == to.y) return to;
    const Leg leg = firstLeg(*field, at);
    if (leg.rest_m == Leg::kNoLeg) return at;  // no way on: the caller's distance says unreachable
    const double length = between(at, leg.end);
    if (length >= left) {
      const double f = left / length;
      return {at.x + (leg.end.x - at.x) * f, at.y + (leg.end.y - at.y) * f};
    }
    at = leg.end;
    left -= length;
    if (leg.ends_at_goal) return to;
  }
  return at;
}

std::vector<Vec2> GridTravel::waypoints(const Vec2& from, const Vec2& to) const {
  std::vector<Vec2> corners;
  if (from.x == to.x && from.y == to.y) return corners;
  const FieldPtr field = fieldTo(to);
  const double d = distanceVia(*field, from);
  if (d == kUnreachable) return corners;
  Vec2 at = from;
  // A leg from a centre is at least a cell long: the way has at most d / cell + 2 legs.
  const int bound = 8 + static_cast<int>(std::min(2.0 * d / map_.resolution, 1e7));
  for (int i = 0; i < bound; ++i) {
    const Leg leg = firstLeg(*field, at);
    if (leg.rest_m == Leg::kNoLeg) break;
    at = leg.end;
    // Straight runs (the same move repeated) are one leg of the path: only turns are corners.
    if (!corners.empty()) {
      const Vec2 a = corners.size() >= 2 ? corners[corners.size() - 2] : from;
      const Vec2 b = corners.back();
      const double cross = (b.x - a.x) * (at.y - b.y) - (b.y - a.y) * (at.x - b.x);
      const double dot = (b.x - a.x) * (at.x - b.x) + (b.y - a.y) * (at.y - b.y);
      if (std::abs(cross) <= 1e-12 * map_.resolution * map_.resolution && dot > 0.0) corners.pop_back();
    }
    corners.push_back(at);
    if (leg.ends_at_goal || (at.x == to.x && at.y == to.y)) {
      corners.back() = to;
      break;
    }
  }
  return corners;
}

}  // namespace glocal
