// Travel on a grid map (grid_travel.h): distances against hand-computed lengths and against
// single-source Dijkstra (grid_paths.h), and a robot driven by toward(): it stays on free cells,
// loses exactly what it drives and arrives after exactly the path length.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "glocal_core/grid_paths.h"
#include "glocal_core/grid_travel.h"
#include "glocal_core/travel.h"

using namespace glocal;

namespace {

// Rows listed top first, as a file has them: '@' blocked.
GridMap gridOf(const std::vector<std::string>& rows, double resolution = 1.0, Vec2 origin = {}) {
  GridMap map;
  map.height = static_cast<int>(rows.size());
  map.width = static_cast<int>(rows.front().size());
  map.resolution = resolution;
  map.origin = origin;
  map.blocked.assign(static_cast<std::size_t>(map.width * map.height), 0);
  for (int r = 0; r < map.height; ++r) {
    for (int c = 0; c < map.width; ++c) map.blocked[map.index({c, map.height - 1 - r})] = rows[r][c] == '@';
  }
  return map;
}

GridTravel travelOn(const std::vector<std::string>& rows, double resolution = 1.0, Vec2 origin = {}) {
  MapSource source;
  source.file = "test.map";
  return GridTravel(source, gridOf(rows, resolution, origin));
}

// A U: a wall in row 1 with the left and right columns open.
const std::vector<std::string> kU = {".....", ".@@@.", "....."};

}  // namespace

TEST(GridTravel, CentreToCentreIsTheShortestFreePath) {
  const GridTravel u = travelOn(kU);
  EXPECT_DOUBLE_EQ(u.distance({0.5, 0.5}, {4.5, 0.5}), 4.0);  // along the bottom row
  // (0,0) -> (0,1) -> (0,2) -> (1,2) -> (2,2): no diagonal past the wall's corner.
  EXPECT_DOUBLE_EQ(u.distance({0.5, 0.5}, {2.5, 2.5}), 4.0);
  EXPECT_DOUBLE_EQ(u.distance({2.5, 2.5}, {0.5, 0.5}), 4.0);
  EXPECT_DOUBLE_EQ(u.distance({2.5, 0.5}, {2.5, 2.5}), 2.0 + 2.0 + 2.0);  // around either end of the wall
  EXPECT_EQ(u.distance({1.5, 0.5}, {1.5, 0.5}), 0.0);
  const GridTravel open = travelOn({"...", "...", "..."}, 2.0);  // 2 m cells
  EXPECT_DOUBLE_EQ(open.distance({1, 1}, {5, 3}), 2.0 * (std::sqrt(2.0) + 1.0));
}

TEST(GridTravel, APointPartWayAlongALegMeasuresTheRestOfIt) {
  const GridTravel u = travelOn(kU);
  // 0.3 m above cell (0,1)'s centre... below it: between (0,0) and (0,1), 0.7 m from (0,0)'s centre.
  EXPECT_DOUBLE_EQ(u.distance({0.5, 1.2}, {2.5, 2.5}), 0.3 + 3.0);
  EXPECT_DOUBLE_EQ(u.distance({0.5, 1.2}, {0.5, 0.5}), 0.7);  // straight back: the cells are side by side
  // Part-way along a move a robot goes on along it (8-connected, no cutting across): from (1.0, 0.5),
  // half-way from (0,0)'s centre to (1,0)'s, to cell (2,1)'s centre is 0.5 + sqrt(2), not the
  // straight sqrt(1.5^2 + 1^2).
  const GridTravel open = travelOn({"...", "...", "..."});
  EXPECT_DOUBLE_EQ(open.distance({1.0, 0.5}, {2.5, 1.5}), 0.5 + std::sqrt(2.0));
  // Half-way along a diagonal, at the corner of four cells: the diagonal's ends are its anchors.
  // (2, 1) is the corner of cells (1,0), (2,0), (1,1), (2,1): best on via (1,1), sqrt(2) from (0,2).
  EXPECT_DOUBLE_EQ(open.distance({2.0, 1.0}, {0.5, 2.5}), std::sqrt(0.5) + std::sqrt(2.0));
  // A point off the lattice goes to its cell's centre first: (0.2, 0.9) in cell (0,0).
  EXPECT_DOUBLE_EQ(open.distance({0.2, 0.9}, {2.5, 0.5}), std::hypot(0.3, 0.4) + 2.0);
}

TEST(GridTravel, PointsThatNoPathJoinsAreUnreachable) {
  const GridTravel split = travelOn({"..@..", "..@..", "..@.."});
  EXPECT_NE(split.region({0.5, 0.5}), split.region({4.5, 0.5}));
  EXPECT_EQ(split.region({0.5, 0.5}), split.region({1.5, 2.5}));
  EXPECT_EQ(split.region({2.5, 0.5}), -1);
  EXPECT_EQ(split.distance({0.5, 0.5}, {4.5, 0.5}), kUnreachable);
  EXPECT_EQ(travelDistance(&split, {0.5, 0.5}, {4.5, 0.5}), kUnreachable);
  // Diagonal neighbours with both sides blocked are not joined (no corner cutting).
  const GridTravel corner = travelOn({".@", "@."});
  EXPECT_NE(corner.region({0.5, 1.5}), corner.region({1.5, 0.5}));
}

TEST(GridTravel, WithoutAMapTravelIsTheStraightLine) {
  EXPECT_EQ(travelDistance(nullptr, {0, 0}, {3, 4}), 5.0);
  const Vec2 p = travelToward(nullptr, {0, 0}, {3, 4}, 2.0, 5.0);
  EXPECT_DOUBLE_EQ(p.x, 1.2);
  EXPECT_DOUBLE_EQ(p.y, 1.6);
}

TEST(GridTravel, ARobotFollowsThePathAroundTheWall) {
  const GridTravel u = travelOn(kU);
  Vec2 at = u.toward({0.5, 0.5}, {2.5, 2.5}, 1.5);  // up the left column
  EXPECT_DOUBLE_EQ(at.x, 0.5);
  EXPECT_DOUBLE_EQ(at.y, 2.0);
  EXPECT_DOUBLE_EQ(u.distance(at, {2.5, 2.5}), 2.5);
  at = u.toward(at, {2.5, 2.5}, 1.0);  // round the corner onto the top row
  EXPECT_DOUBLE_EQ(at.x, 1.0);
  EXPECT_DOUBLE_EQ(at.y, 2.5);
  at = u.toward(at, {2.5, 2.5}, 5.0);
  EXPECT_EQ(at.x, 2.5);
  EXPECT_EQ(at.y, 2.5);
}

// All-pairs path lengths by Floyd-Warshall over the 8-connected moves (a diagonal only between
// free sides): an oracle independent of the Dijkstra searches the model runs.
std::vector<double> floydWarshall(const GridMap& map) {
  const std::size_t n = map.blocked.size();
  std::vector<double> d(n * n, kUnreachable);
  for (int row = 0; row < map.height; ++row) {
    for (int col = 0; col < map.width; ++col) {
      const GridCell c{col, row};
      if (!map.free(c)) continue;
      d[map.index(c) * n + map.index(c)] = 0.0;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const GridCell m{col + dc, row + dr};
          const bool diagonal = dr != 0 && dc != 0;
          if ((dr == 0 && dc == 0) || !map.free(m)) continue;
          if (diagonal && (!map.free({col + dc, row}) || !map.free({col, row + dr}))) continue;
          d[map.index(c) * n + map.index(m)] = (diagonal ? std::sqrt(2.0) : 1.0) * map.resolution;
        }
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) d[i * n + j] = std::min(d[i * n + j], d[i * n + k] + d[k * n + j]);
  return d;
}

// Random free cells of a 20 % random map: the model's d between cell centres is the oracle's
// path length, the corners of the way sum to it, every leg between corners keeps to free cells
// (sampled every 1 cm), and a robot driving random steps loses exactly what it drives and arrives
// on the goal itself.
TEST(GridTravel, RandomDrivesOnARandomMap) {
  std::mt19937 rng(7);
  std::vector<std::string> rows(14, std::string(14, '.'));
  for (auto& row : rows) {
    for (char& c : row) c = std::uniform_real_distribution<double>(0, 1)(rng) < 0.2 ? '@' : '.';
  }
  const GridTravel travel = travelOn(rows, 0.5, {-3.0, 2.0});
  const GridMap& map = travel.map();
  const std::vector<double> oracle_table = floydWarshall(map);
  std::vector<GridCell> free;
  for (int r = 0; r < map.height; ++r)
    for (int c = 0; c < map.width; ++c)
      if (map.free({c, r})) free.push_back({c, r});
  int drives = 0;
  for (int trial = 0; trial < 200 && drives < 60; ++trial) {
    const GridCell a = free[rng() % free.size()], b = free[rng() % free.size()];
    const Vec2 from = map.centreOf(a), to = map.centreOf(b);
    const double oracle = oracle_table[map.index(a) * map.blocked.size() + map.index(b)];
    EXPECT_NEAR(travel.distance(from, to), oracle, 1e-9);
    if (oracle == kUnreachable || oracle == 0.0) continue;
    ++drives;
    double corners_length = 0.0;
    Vec2 at = from;
    for (const Vec2& corner : travel.waypoints(from, to)) {
      const double length = std::hypot(corner.x - at.x, corner.y - at.y);
      for (double f = 0.0; f <= 1.0; f += 0.01 / length) {
        ASSERT_TRUE(map.free(map.cellOf({at.x + (corner.x - at.x) * f, at.y + (corner.y - at.y) * f})));
      }
      corners_length += length;
      at = corner;
    }
    EXPECT_NEAR(corners_length, oracle, 1e-9);
    at = from;
    int steps = 0;
    for (; steps < 10000; ++steps) {
      const double before = travel.distance(at, to);
      const double s = std::uniform_real_distribution<double>(0.01, 1.5)(rng);
      if (s >= before) {
        at = travel.toward(at, to, before);  // the last step lands on the goal itself
        break;
      }
      const Vec2 next = travel.toward(at, to, s);
      ASSERT_TRUE(map.free(map.cellOf(next)));
      ASSERT_NEAR(travel.distance(next, to), before - s, 1e-9);
      at = next;
    }
    EXPECT_EQ(at.x, to.x);
    EXPECT_EQ(at.y, to.y);
    EXPECT_LE(steps, static_cast<int>(oracle / 0.01) + 1);
  }
  EXPECT_GE(drives, 40);
}

// Far from the origin (a map_server map placed at UTM coordinates) rounding is larger than a
// billionth of a cell: a robot taking short diagonal steps still stays on its moves and arrives.
TEST(GridTravel, FarFromTheOriginARobotStillArrives) {
  const GridTravel open = travelOn({"......", "......", "......", "......"}, 0.05, {500000.0, 6000000.0});
  const Vec2 from = open.snap({500000.01, 6000000.01}), to = open.snap({500000.29, 6000000.19});
  const double d = open.distance(from, to);
  EXPECT_NEAR(d, 0.05 * (3.0 * std::sqrt(2.0) + 2.0), 1e-6);
  Vec2 at = from;
  int steps = 0;
  while (open.distance(at, to) > 0.013 && steps < 1000) {
    at = open.toward(at, to, 0.013);
    ++steps;
  }
  EXPECT_LE(steps, static_cast<int>(d / 0.013) + 1);  // each step takes 0.013 m off the way
  at = open.toward(at, to, open.distance(at, to));
  EXPECT_EQ(at.x, to.x);
  EXPECT_EQ(at.y, to.y);
}

// Threads asking for fields at once get what one thread computes alone.
TEST(GridTravel, FieldsAreSharedAcrossThreads) {
  const GridTravel u = travelOn(kU);
  std::vector<double> alone;
  for (int i = 0; i < 5; ++i) alone.push_back(travelOn(kU).distance({0.5 + i, 0.5}, {2.5, 2.5}));
  std::vector<std::thread> threads;
  std::vector<std::vector<double>> seen(4);
  for (int k = 0; k < 4; ++k) {
    threads.emplace_back([&, k] {
      for (int i = 0; i < 5; ++i) seen[k].push_back(u.distance({0.5 + i, 0.5}, {2.5, 2.5}));
    });
  }
  for (auto& t : threads) t.join();
  for (const auto& s : seen) EXPECT_EQ(s, alone);
}

TEST(GridTravel, FieldsAreCachedAndBounded) {
  MapSource source;
  GridTravel tiny(source, gridOf(kU), 1);  // room for the minimum, two fields
  const auto a = tiny.fieldTo({0.5, 0.5});
  EXPECT_EQ(tiny.fieldTo({0.5, 0.5}), a);  // cached
  tiny.fieldTo({4.5, 0.5});
  tiny.fieldTo({2.5, 2.5});  // evicts the least recently used, {0.5, 0.5}
  EXPECT_NE(tiny.fieldTo({0.5, 0.5}), a);
  EXPECT_EQ(tiny.fieldTo({0.5, 0.5})->length, a->length);  // recomputed, the same values
}

TEST(GridTravel, WaypointsAreTheTurnsOfTheWayDriven) {
  const GridTravel u = travelOn(kU);
  // Up the left column, along the top row: one turn at (0.5, 2.5).
  const std::vector<Vec2> way = u.waypoints({0.5, 0.5}, {2.5, 2.5});
  ASSERT_EQ(way.size(), 2u);
  EXPECT_EQ(way[0].x, 0.5);
  EXPECT_EQ(way[0].y, 2.5);
  EXPECT_EQ(way[1].x, 2.5);
  EXPECT_EQ(way[1].y, 2.5);
  // Part-way along a move: on to its end, then the rest.
  const std::vector<Vec2> rest = u.waypoints({0.5, 1.2}, {2.5, 2.5});
  ASSERT_EQ(rest.size(), 2u);
  EXPECT_EQ(rest[0].y, 2.5);
  EXPECT_TRUE(u.waypoints({0.5, 0.5}, {0.5, 0.5}).empty());
  const GridTravel split = travelOn({"..@..", "..@..", "..@.."});
  EXPECT_TRUE(split.waypoints({0.5, 0.5}, {4.5, 0.5}).empty());
  const std::vector<Vec2> open = travelWaypoints(nullptr, {0, 0}, {3, 4});
  ASSERT_EQ(open.size(), 1u);
  EXPECT_EQ(open[0].x, 3.0);
  // The way's length is d: summed over the corners.
  const GridTravel random = travelOn({"....@...", ".@@.@.@.", "...@..@.", ".@...@..", "...@...."});
  const Vec2 from{0.5, 0.5}, to{7.5, 4.5};
  double length = 0.0;
  Vec2 at = from;
  for (const Vec2& corner : random.waypoints(from, to)) {
    length += std::hypot(corner.x - at.x, corner.y - at.y);
    at = corner;
  }
  EXPECT_DOUBLE_EQ(length, random.distance(from, to));
}

TEST(GridTravel, ARouteIsDrivenThroughEveryTaskThenToTheNearestDepot) {
  Mission m;
  m.capabilities = {"c"};
  m.tasks.push_back(Task{"t0", {3, 4}, 0, 1.0});
  m.tasks.push_back(Task{"t1", {3, 0}, 0, 1.0});
  EXPECT_EQ(routeWaypoints(m, {0, 0}, {0, 1}).size(), 3u);  // from, t0, t1
  m.depots = {{10, 0}, {3, -1}};
  const std::vector<Vec2> way = routeWaypoints(m, {0, 0}, {0, 1});
  ASSERT_EQ(way.size(), 4u);
  EXPECT_EQ(way[3].y, -1.0);  // the nearer depot
  MapSource source;
  m.map = std::make_shared<const GridTravel>(source, gridOf(kU));
  m.depots.clear();
  m.tasks = {Task{"t0", {2.5, 2.5}, 0, 1.0}};
  const std::vector<Vec2> on_map = routeWaypoints(m, {0.5, 0.5}, {0});
  ASSERT_EQ(on_map.size(), 3u);  // from, the corner at (0.5, 2.5), t0
  EXPECT_EQ(on_map[1].y, 2.5);
}
