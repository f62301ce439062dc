#include "glocal_core/grid_paths.h"

#include <cmath>
#include <functional>
#include <queue>
#include <utility>

namespace glocal {

std::vector<double> pathLengthsFrom(const GridMap& map, const GridCell& from) {
  return pathLengthsFrom(map, std::vector<std::pair<GridCell, double>>{{from, 0.0}});
}

std::vector<double> pathLengthsFrom(const GridMap& map, const std::vector<std::pair<GridCell, double>>& sources) {
  std::vector<double> length(map.blocked.size(), kUnreachable);
  const double straight = map.resolution, diagonal = map.resolution * std::sqrt(2.0);
  using Entry = std::pair<double, std::size_t>;  // (length, cell index)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  for (const auto& [cell, start] : sources) {
    if (!map.free(cell) || !(start < length[map.index(cell)])) continue;
    length[map.index(cell)] = start;
    open.push({start, map.index(cell)});
  }
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > length[i]) continue;  // a longer entry left behind by a shorter one
    const GridCell c{static_cast<int>(i % static_cast<std::size_t>(map.width)),
                     static_cast<int>(i / static_cast<std::size_t>(map.width))};
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if (dr == 0 && dc == 0) continue;
        const GridCell n{c.col + dc, c.row + dr};
        if (!freeStep(map, c, dc, dr)) continue;
        const bool diag = dr != 0 && dc != 0;
        const double next = d + (diag ? diagonal : straight);
        const std::size_t j = map.index(n);
        if (next < length[j]) {
          length[j] = next;
          open.push({next, j});
        }
      }
    }
  }
  return length;
}

PathTable pathTable(const GridMap& map, const std::vector<GridCell>& points) {
  PathTable table;
  table.size = points.size();
  table.length.assign(table.size * table.size, kUnreachable);
  for (std::size_t i = 0; i < points.size(); ++i) {
    // Points on one cell share a search.
    std::size_t same = i;
    for (std::size_t k = 0; k < i && same == i; ++k) same = points[k] == points[i] ? k : i;
    if (same != i) {
      std::copy(table.length.begin() + static_cast<long>(same * table.size),
                table.length.begin() + static_cast<long>((same + 1) * table.size),
                table.length.begin() + static_cast<long>(i * table.size));
      continue;
    }
    const std::vector<double> lengths = pathLengthsFrom(map, points[i]);
    for (std::size_t j = 0; j < points.size(); ++j)
      table.length[i * table.size + j] = map.inside(points[j]) ? lengths[map.index(points[j])] : kUnreachable;
  }
  return table;
}

}  // namespace glocal
