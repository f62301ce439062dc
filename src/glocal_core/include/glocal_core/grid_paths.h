#pragma once
// Shortest free paths on a grid map (grid_map.h): 8-connected, a diagonal step only where both
// cells beside it are free too (no corner cutting), steps of one cell size straight and sqrt(2)
// of it diagonally. Distances are between cell centres: a graph metric (zero on the same cell,
// symmetric, the triangle inequality), so the planner's travel table stays a metric.
#include <limits>
#include <utility>
#include <vector>

#include "glocal_core/grid_map.h"

namespace glocal {

constexpr double kUnreachable = std::numeric_limits<double>::infinity();

// The one move rule: from a free cell one step (dc, dr), each in {-1, 0, 1}, to a free cell, and
// for a diagonal both cells beside it free too (no corner cutting). Dijkstra and the free regions
// step from cells known free; the travel model asks freeMove of any two cells.
inline bool freeStep(const GridMap& map, const GridCell& from, int dc, int dr) {
  if (!map.free({from.col + dc, from.row + dr})) return false;
  return dc == 0 || dr == 0 || (map.free({from.col + dc, from.row}) && map.free({from.col, from.row + dr}));
}
inline bool freeMove(const GridMap& map, const GridCell& from, const GridCell& to) {
  const int dc = to.col - from.col, dr = to.row - from.row;
  return dc >= -1 && dc <= 1 && dr >= -1 && dr <= 1 && map.free(from) && freeStep(map, from, dc, dr);
}

// Path length [m] from `from` to every cell (kUnreachable where no path leads, and from a blocked
// cell). Dijkstra with a binary heap: O(cells log cells).
std::vector<double> pathLengthsFrom(const GridMap& map, const GridCell& from);
// The same from several sources at once, each with the length it starts with [m]: per cell the
// least (start + path length) over the sources. Blocked sources are skipped.
std::vector<double> pathLengthsFrom(const GridMap& map, const std::vector<std::pair<GridCell, double>>& sources);

// Path lengths between every pair of points (cells of the map), one search per point: row i
// holds the lengths from points[i] to every point, kUnreachable where there is no path.
struct PathTable {
  std::size_t size = 0;
  std::vector<double> length;  // size * size [m]
  double at(std::size_t from, std::size_t to) const { return length[from * size + to]; }
};
PathTable pathTable(const GridMap& map, const std::vector<GridCell>& points);

}  // namespace glocal
