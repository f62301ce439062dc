#pragma once
// Occupancy grid maps (docs/file-formats.md, "Maps"), read from the two formats robotics and
// multi-agent path finding use: ROS map_server's YAML + PGM (resolution, origin, thresholds,
// negate) and the MovingAI benchmark's .map text format (the mission gives the cell size and
// origin). Cell (col, row) has row 0 at the bottom, as in map_server's world frame: its centre is
// origin + ((col + 0.5) * resolution, (row + 0.5) * resolution). Both files store the top row
// first. A malformed file is a MapError naming the file, the line (or field) and the value.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "glocal_core/mission.h"

namespace glocal {

class MapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The largest map read (a malformed header must not allocate gigabytes): 64 million cells, e.g.
// 8000 x 8000 at 5 cm, a 400 m square.
constexpr long long kMaxMapCells = 64LL * 1000 * 1000;

struct GridCell {
  int col = 0, row = 0;
  bool operator==(const GridCell& o) const { return col == o.col && row == o.row; }
};

struct GridMap {
  int width = 0, height = 0;          // cells
  double resolution = 1.0;            // cell size [m]
  Vec2 origin;                        // world position of the lower-left corner of cell (0, 0) [m]
  std::vector<std::uint8_t> blocked;  // width * height, row-major from row 0 (the bottom): 1 = not free

  bool inside(const GridCell& c) const { return c.col >= 0 && c.row >= 0 && c.col < width && c.row < height; }
  bool free(const GridCell& c) const { return inside(c) && !blocked[index(c)]; }
  std::size_t index(const GridCell& c) const {
    return static_cast<std::size_t>(c.row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c.col);
  }
  // The cell holding a world point (it may lie outside the map: check inside()).
  GridCell cellOf(const Vec2& p) const;
  Vec2 centreOf(const GridCell& c) const;
};

// A MovingAI .map file ("type octile", "height H", "width W", "map", then H rows of W characters:
// '.', 'G' and 'S' free; '@', 'O', 'T' and 'W' not). `cell_size_m` > 0.
GridMap readMovingAiMap(const std::string& path, double cell_size_m, const Vec2& origin);
// A map_server YAML file (image, resolution, origin [x, y, yaw], negate, occupied_thresh,
// free_thresh; mode trinary or absent) and its PGM image (P2 or P5, 8-bit), the image path
// relative to the YAML file's folder. A cell is free when its occupancy, (255 - value) / 255
// (value / 255 with negate), is below free_thresh; unknown cells (between the thresholds) count
// as not free: a robot must not plan through what its map does not know. A yaw other than 0 is
// refused.
GridMap readMapServerMap(const std::string& yaml_path);

// The largest robot radius, in cells, inflation takes (a radius in the wrong unit must not hang
// the loader: the work grows with its square).
constexpr double kMaxInflationCells = 200.0;

// The map with every cell within `radius_m` of a blocked cell (centre to centre) blocked too:
// the cells a robot of that radius can stand on (costmap_2d's inscribed radius, without costs).
GridMap inflate(const GridMap& map, double radius_m);

}  // namespace glocal
