// Travel on a grid map (grid_travel.h): distances against hand-computed lengths and against
// single-source Dijkstra (grid_paths.h), and a robot driven by toward(): it stays on free cells,
// loses exactly what it drives and arrives after exactly the path length.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

// Random free cells of a 20 % random map: the model's d between cell centres is Dijkstra's path
// length, and a robot driving in random steps stays on free cells (sampled every 1 cm), loses
// what it drives, and arrives after exactly that length.
TEST(GridTravel, RandomDrivesOnARandomMap) {
  std::mt19937 rng(7);
  std::vector<std::string> rows(24, std::string(24, '.'));
  for (auto& row : rows) {
    for (char& c : row) c = std::uniform_real_distribution<double>(0, 1)(rng) < 0.2 ? '@' : '.';
  }
  const GridTravel travel = travelOn(rows, 0.5, {-3.0, 2.0});
  const GridMap& map = travel.map();
  std::vector<GridCell> free;
  for (int r = 0; r < map.height; ++r)
    for (int c = 0; c < map.width; ++c)
      if (map.free({c, r})) free.push_back({c, r});
  int drives = 0;
  for (int trial = 0; trial < 200 && drives < 60; ++trial) {
    const GridCell a = free[rng() % free.size()], b = free[rng() % free.size()];
    const Vec2 from = map.centreOf(a), to = map.centreOf(b);
    const double oracle = pathLengthsFrom(map, a)[map.index(b)];
    EXPECT_NEAR(travel.distance(from, to), oracle, 1e-9);
    if (oracle == kUnreachable || oracle == 0.0) continue;
    ++drives;
    Vec2 at = from;
    double driven = 0.0;
    for (int step = 0; step < 10000; ++step) {
      const double before = travel.distance(at, to);
      // Short steps (under half a cell: a step turns at most once, near a centre, so the chord from
      // one position to the next stays in that centre's cell) on every other drive, long ones else.
      const bool short_steps = drives % 2 == 0;
      const double s = std::uniform_real_distribution<double>(0.01, short_steps ? 0.2 : 1.5)(rng);
      if (s >= before) {
        driven += before;
        at = to;
        break;
      }
      const Vec2 next = travel.toward(at, to, s);
      const double length = std::hypot(next.x - at.x, next.y - at.y);
      for (double f = 0.0; short_steps && f <= 1.0; f += 0.01 / std::max(length, 0.01)) {
        ASSERT_TRUE(map.free(map.cellOf({at.x + (next.x - at.x) * f, at.y + (next.y - at.y) * f})))
            << "from (" << at.x << ", " << at.y << ") to (" << next.x << ", " << next.y << ") at " << f << ", goal ("
            << to.x << ", " << to.y << ")";
      }
      EXPECT_NEAR(travel.distance(next, to), before - s, 1e-9);
      driven += s;
      at = next;
    }
    EXPECT_EQ(at.x, to.x);
    EXPECT_NEAR(driven, oracle, 1e-9);
  }
  EXPECT_GE(drives, 40);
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
