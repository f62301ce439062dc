// Grid maps: both file formats (and their errors, naming file and line or field), inflation, and
// shortest free paths against hand-computed lengths.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "glocal_core/grid_map.h"
#include "glocal_core/grid_paths.h"

using namespace glocal;

namespace {
std::string write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("glocal_grid_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

std::string mapError(const std::function<void()>& read) {
  try {
    read();
  } catch (const MapError& e) {
    return e.what();
  }
  return "";
}

// 4 x 3, row 0 of the file is the top: a wall in the middle column with a gap at the bottom.
const char* kSmall =
    "type octile\n"
    "height 3\n"
    "width 4\n"
    "map\n"
    ".@..\n"
    ".@..\n"
    "....\n";
}  // namespace

TEST(GridMap, MovingAiRowsFromTheTopAndCellCentres) {
  const GridMap map = readMovingAiMap(write("small.map", kSmall), 2.0, {10.0, 20.0});
  ASSERT_EQ(map.width, 4);
  ASSERT_EQ(map.height, 3);
  EXPECT_FALSE(map.free({1, 2}));  // the file's first row is the map's top row (row 2)
  EXPECT_FALSE(map.free({1, 1}));
  EXPECT_TRUE(map.free({1, 0}));
  EXPECT_TRUE(map.free({0, 2}));
  EXPECT_FALSE(map.free({4, 0}));  // outside
  const Vec2 c = map.centreOf({1, 0});
  EXPECT_DOUBLE_EQ(c.x, 13.0);  // 10 + 1.5 * 2
  EXPECT_DOUBLE_EQ(c.y, 21.0);  // 20 + 0.5 * 2
  EXPECT_EQ(map.cellOf({13.9, 21.9}), (GridCell{1, 0}));
  EXPECT_EQ(map.cellOf({9.9, 20.0}), (GridCell{-1, 0}));
}

TEST(GridMap, MovingAiErrorsNameFileAndLine) {
  const std::string short_row = write("short.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n");
  EXPECT_EQ(mapError([&] { readMovingAiMap(short_row, 1, {}); }),
            short_row + ":6: row of 2 characters, the header says width 3");
  const std::string bad_char = write("char.map", "type octile\nheight 1\nwidth 3\nmap\n.x.\n");
  EXPECT_EQ(mapError([&] { readMovingAiMap(bad_char, 1, {}); }), bad_char + ":5: unknown cell 'x' in column 2");
  const std::string bad_height = write("height.map", "type octile\nheight -4\nwidth 3\nmap\n");
  EXPECT_NE(mapError([&] { readMovingAiMap(bad_height, 1, {}); }).find(bad_height + ":2: expected 'height N'"),
            std::string::npos);
  const std::string missing_rows = write("rows.map", "type octile\nheight 3\nwidth 1\nmap\n.\n");
  EXPECT_EQ(mapError([&] { readMovingAiMap(missing_rows, 1, {}); }), missing_rows + ":6: ends after 1 of 3 rows");
  EXPECT_NE(mapError([&] { readMovingAiMap("/no/such.map", 1, {}); }).find("/no/such.map: cannot read"),
            std::string::npos);
  EXPECT_NE(mapError([&] { readMovingAiMap(short_row, 0.0, {}); }).find("cell size must be > 0"), std::string::npos);
}

TEST(GridMap, MapServerThresholdsNegateAndOrigin) {
  // 3 x 2 P2 image, top row first: 254 free, 0 occupied, 205 unknown (occupancy 0.196 with
  // free_thresh 0.196 is not below it), 128 between the thresholds, 255 and 250 free.
  write("tiny.pgm", "P2\n# made by hand\n3 2\n255\n254 0 205\n128 255 250\n");
  const std::string yaml = write("tiny.yaml", "image: glocal_grid_" + std::to_string(::getpid()) +
                                                  "_tiny.pgm\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\n"
                                                  "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const GridMap map = readMapServerMap(yaml);
  ASSERT_EQ(map.width, 3);
  ASSERT_EQ(map.height, 2);
  EXPECT_TRUE(map.free({0, 1}));   // 254: occupancy 0.004
  EXPECT_FALSE(map.free({1, 1}));  // 0: occupied
  EXPECT_FALSE(map.free({2, 1}));  // 205: 0.196, not below free_thresh: unknown
  EXPECT_FALSE(map.free({0, 0}));  // 128: 0.498, unknown
  EXPECT_TRUE(map.free({1, 0}));
  EXPECT_TRUE(map.free({2, 0}));
  EXPECT_DOUBLE_EQ(map.centreOf({0, 0}).x, -0.975);
  EXPECT_DOUBLE_EQ(map.centreOf({0, 0}).y, 2.025);
  // negate: 1 reads white as occupied.
  const std::string negated = write("neg.yaml", "image: glocal_grid_" + std::to_string(::getpid()) +
                                                    "_tiny.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 1\n"
                                                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_TRUE(readMapServerMap(negated).free({1, 1}));
  EXPECT_FALSE(readMapServerMap(negated).free({0, 1}));
}

TEST(GridMap, MapServerErrorsNameFileAndField) {
  write("one.pgm", "P5\n1 1\n255\n\xfe");
  const std::string pid = std::to_string(::getpid());
  const std::string yaw =
      write("yaw.yaml",
            "image: glocal_grid_" + pid +
                "_one.pgm\nresolution: 1\norigin: [0, 0, 0.5]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_EQ(mapError([&] { readMapServerMap(yaw); }),
            yaw + ": origin yaw = '0.5': must be 0 (rotated maps are not supported)");
  const std::string res =
      write("res.yaml",
            "image: glocal_grid_" + pid +
                "_one.pgm\nresolution: -2\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_EQ(mapError([&] { readMapServerMap(res); }), res + ": resolution = '-2': must be > 0 m per cell");
  const std::string neg =
      write("negate.yaml",
            "image: glocal_grid_" + pid +
                "_one.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: yes\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_EQ(mapError([&] { readMapServerMap(neg); }), neg + ": negate = 'yes': must be 0 or 1");
  const std::string missing =
      write("missing.yaml", "image: glocal_grid_" + pid +
                                "_one.pgm\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_EQ(mapError([&] { readMapServerMap(missing); }), missing + ": resolution is missing");
  write("cut.pgm", "P5\n2 2\n255\n\xfe\xfe");
  const std::string cut =
      write("cut.yaml",
            "image: glocal_grid_" + pid +
                "_cut.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_NE(mapError([&] { readMapServerMap(cut); }).find("_cut.pgm: the image ends after 2 of 4 pixels"),
            std::string::npos);
  const std::string mode = write("mode.yaml", "image: glocal_grid_" + pid +
                                                  "_one.pgm\nmode: scale\nresolution: 1\norigin: [0, 0, 0]\nnegate: "
                                                  "0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_EQ(mapError([&] { readMapServerMap(mode); }),
            mode + ": mode = 'scale': must be trinary (scale and raw maps are not occupancy grids)");
}

TEST(GridMap, InflationBlocksCellsWithinTheRadius) {
  // 5 x 5, one blocked cell in the centre (2, 2); cell size 1 m.
  const GridMap map = readMovingAiMap(
      write("dot.map", "type octile\nheight 5\nwidth 5\nmap\n.....\n.....\n..@..\n.....\n.....\n"), 1.0, {});
  const GridMap r1 = inflate(map, 1.0);  // the 4 orthogonal neighbours (distance 1), not the diagonals (1.41)
  EXPECT_FALSE(r1.free({2, 3}));
  EXPECT_FALSE(r1.free({1, 2}));
  EXPECT_TRUE(r1.free({1, 1}));
  const GridMap r15 = inflate(map, 1.5);  // and the diagonals, not distance 2
  EXPECT_FALSE(r15.free({1, 1}));
  EXPECT_TRUE(r15.free({0, 2}));
  EXPECT_EQ(inflate(map, 0.4).blocked, map.blocked);
}

TEST(GridPaths, HandComputedLengthsAroundAWallWithoutCuttingCorners) {
  // kSmall, cell size 2 m; the wall is (1, 1) and (1, 2), row 0 at the bottom.
  // (0, 2) -> (2, 2): the diagonals (0, 1) -> (1, 0) and (1, 0) -> (2, 1) would pass the wall's
  // corner (1, 1): refused. So six straight steps down, round the wall's end and up: 12 m.
  // (0, 0) -> (3, 2): two steps right, the diagonal (2, 0) -> (3, 1) (beside it (3, 0) and
  // (2, 1), both free), one step up: 2 + 2 + 2 sqrt 2 + 2 m.
  const GridMap map = readMovingAiMap(write("small2.map", kSmall), 2.0, {});
  const std::vector<double> from = pathLengthsFrom(map, {0, 2});
  EXPECT_DOUBLE_EQ(from[map.index({2, 2})], 12.0);
  EXPECT_NEAR(pathLengthsFrom(map, {0, 0})[map.index({3, 2})], 6.0 + 2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(pathLengthsFrom(map, {1, 1})[map.index({0, 0})], kUnreachable);  // from a blocked cell
}

TEST(GridPaths, UnreachableCellsAndTheTable) {
  // Two rooms with no door: (0, 0) cannot reach (2, 0).
  const GridMap map = readMovingAiMap(write("rooms.map", "type octile\nheight 2\nwidth 3\nmap\n.@.\n.@.\n"), 1.0, {});
  const PathTable t = pathTable(map, {{0, 0}, {0, 1}, {2, 0}, {0, 0}});
  EXPECT_DOUBLE_EQ(t.at(0, 1), 1.0);
  EXPECT_DOUBLE_EQ(t.at(1, 0), 1.0);
  EXPECT_EQ(t.at(0, 2), kUnreachable);
  EXPECT_EQ(t.at(2, 1), kUnreachable);
  EXPECT_DOUBLE_EQ(t.at(2, 2), 0.0);
  EXPECT_DOUBLE_EQ(t.at(3, 1), 1.0);  // a point on a cell already searched
  EXPECT_DOUBLE_EQ(t.at(0, 3), 0.0);
}

TEST(GridPaths, OpenGridIsOctileDistance) {
  // No obstacles: the length is the octile distance, max + (sqrt 2 - 1) min of the offsets.
  std::string text = "type octile\nheight 6\nwidth 9\nmap\n";
  for (int r = 0; r < 6; ++r) text += ".........\n";
  const GridMap map = readMovingAiMap(write("open.map", text), 0.5, {});
  const std::vector<double> from = pathLengthsFrom(map, {2, 1});
  for (int row = 0; row < 6; ++row) {
    for (int col = 0; col < 9; ++col) {
      const double dx = std::abs(col - 2), dy = std::abs(row - 1);
      const double octile = 0.5 * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
      EXPECT_NEAR(from[map.index({col, row})], octile, 1e-12) << col << "," << row;
    }
  }
}
