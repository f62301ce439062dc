// Missions on grid maps (mission_map.h, the `map:` entry of docs/file-formats.md): points snapped
// to their cells' centres, the refusals (off the map, on an obstacle or within the robot radius of
// one, cut off from the others, bad map fields) naming field, value and cell, the file written
// back, and the planner's travel table along the map's free paths.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "glocal_core/grid_paths.h"
#include "glocal_core/grid_travel.h"
#include "glocal_core/mission_error.h"
#include "glocal_core/mission_io.h"
#include "glocal_core/planning_problem.h"
#include "glocal_core/travel.h"
#include "glocal_core/travel_table.h"

using namespace glocal;

namespace {

std::filesystem::path scratch() {
  const auto dir = std::filesystem::temp_directory_path() / ("glocal_mission_map_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

// 6 x 3 cells of 1 m, a wall in column 3 with no gap: two regions. Row 0 of the file is the top.
const char* kSplitMap = "type octile\nheight 3\nwidth 6\nmap\n...@..\n...@..\n...@..\n";
// 6 x 3 with a gap in the wall at the bottom row.
const char* kGapMap = "type octile\nheight 3\nwidth 6\nmap\n...@..\n...@..\n......\n";

std::string mission(const std::string& map_entry, const std::string& task_position) {
  return "mission: {name: m, v_max: 1}\n"
         "capabilities: [c]\n"
         "agents:\n  - {name: a0, position: [0.2, 0.7], capabilities: [c]}\n"
         "tasks:\n  - {name: t0, position: [1.9, 2.1], capability: c, duration: 1}\n"
         "  - {name: t1, position: " +
         task_position + ", capability: c, duration: 1}\n" + map_entry;
}

std::string errorOf(const std::string& text, const std::string& source) {
  try {
    parseMission(text, source);
  } catch (const MissionError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MissionMap, PointsStandOnTheirCellsCentresAndTravelFollowsTheMap) {
  const auto dir = scratch();
  write(dir / "gap.map", kGapMap);
  const Mission m =
      parseMission(mission("map: {file: gap.map, cell_size: 1}\n", "[5.5, 2.5]"), (dir / "m.yaml").string());
  ASSERT_TRUE(m.map);
  EXPECT_EQ(m.map->source().format, "movingai");
  EXPECT_EQ(m.agents[0].position.x, 0.5);
  EXPECT_EQ(m.agents[0].position.y, 0.5);
  EXPECT_EQ(m.tasks[0].position.x, 1.5);
  EXPECT_EQ(m.tasks[0].position.y, 2.5);
  // a0 (0,0) to t1 (5,2) through the gap at (3,0): (0,0) -> (2,0) 2 m, (3,0) 1 m, (4,0) 1 m,
  // diagonal to (5,1) sqrt 2, up to (5,2) 1 m.
  EXPECT_DOUBLE_EQ(travelDistance(m.travel(), m.agents[0].position, m.tasks[1].position), 5.0 + std::sqrt(2.0));
  // The planner's travel table holds the same times (v_max 1 m/s).
  const PlanningProblem problem = initialProblem(m);
  const TravelTable table(problem);
  EXPECT_DOUBLE_EQ(table.time(table.startNode(0), 1), 5.0 + std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(table.time(0, 1), travelDistance(m.travel(), m.tasks[0].position, m.tasks[1].position));
}

TEST(MissionMap, APointOnAnObstacleOrOffTheMapIsRefusedWithItsCell) {
  const auto dir = scratch();
  write(dir / "gap.map", kGapMap);
  const std::string source = (dir / "m.yaml").string();
  const std::string on_wall = errorOf(mission("map: {file: gap.map, cell_size: 1}\n", "[3.5, 1.5]"), source);
  EXPECT_NE(on_wall.find("tasks[1].position = '[3.5, 1.5]'"), std::string::npos) << on_wall;
  EXPECT_NE(on_wall.find("task t1 stands on cell (3, 1), an obstacle"), std::string::npos) << on_wall;
  const std::string outside = errorOf(mission("map: {file: gap.map, cell_size: 1}\n", "[6.5, 1.5]"), source);
  EXPECT_NE(outside.find("cell (6, 1) lies outside the map gap.map (6 x 3 cells)"), std::string::npos) << outside;
  const std::string far = errorOf(mission("map: {file: gap.map, cell_size: 1}\n", "[1000.5, 1.5]"), source);
  EXPECT_NE(far.find("cell (1000, 1) lies outside"), std::string::npos) << far;
  // A robot of radius 1 m cannot stand next to the wall: (2,1) is within 1 m of (3,1).
  const std::string inflated =
      errorOf(mission("map: {file: gap.map, cell_size: 1, robot_radius: 1}\n", "[2.5, 1.5]"), source);
  EXPECT_NE(inflated.find("within the robot radius of an obstacle"), std::string::npos) << inflated;
}

TEST(MissionMap, ATaskNoRobotCanReachMakesTheMissionInfeasible) {
  const auto dir = scratch();
  write(dir / "split.map", kSplitMap);
  const std::string text =
      errorOf(mission("map: {file: split.map, cell_size: 1}\n", "[5.5, 2.5]"), (dir / "m.yaml").string());
  EXPECT_NE(text.find("tasks[1].position"), std::string::npos) << text;
  EXPECT_NE(text.find("task t1 at cell (5, 2) cannot be reached from agent a0 at cell (0, 0)"), std::string::npos)
      << text;
  EXPECT_NE(text.find("infeasible"), std::string::npos) << text;
}

TEST(MissionMap, BadMapEntriesNameTheirField) {
  const auto dir = scratch();
  write(dir / "gap.map", kGapMap);
  const std::string source = (dir / "m.yaml").string();
  const auto fails = [&](const std::string& entry, const std::string& expected) {
    const std::string text = errorOf(mission(entry, "[5.5, 2.5]"), source);
    EXPECT_NE(text.find(expected), std::string::npos) << entry << " -> " << text;
  };
  fails("map: {file: gap.map}\n", "map.cell_size = '': required field is missing");
  fails("map: {file: gap.map, cell_size: 0}\n", "map.cell_size = '0': must be a cell size > 0 m");
  fails("map: {file: gap.map, cell_size: 1, robot_radius: -1}\n", "map.robot_radius = '-1'");
  fails("map: {file: gap.map, cell_size: 1, colour: red}\n", "map.colour = 'red': unknown field");
  fails("map: {file: gap.png, cell_size: 1}\n", "map.file = 'gap.png': the map format must be");
  fails("map: {file: gap.map, cell_size: 1, format: png}\n", "map.format = 'png'");
  fails("map: {file: missing.map, cell_size: 1}\n", "map.file = 'missing.map': cannot use the map:");
  fails("map: {file: office.yaml, cell_size: 1}\n", "map.cell_size = '1': a map_server map gives it in its own YAML");
  write(dir / "broken.map", "type octile\nheight 3\nwidth 6\nmap\n...@..\n");
  fails("map: {file: broken.map, cell_size: 1}\n", "broken.map:6");
  // A header that would take 10^10 cells is refused before anything is allocated.
  write(dir / "huge.map", "type octile\nheight 100000\nwidth 100000\nmap\n");
  fails("map: {file: huge.map, cell_size: 1}\n", "100000 x 100000 cells: more than 64000000 cells");
  // A radius in the wrong unit (cm for m) is refused, not inflated for minutes.
  fails("map: {file: gap.map, cell_size: 0.01, robot_radius: 35}\n",
        "map.robot_radius = '35': cannot use the map: robot radius");
}

TEST(MissionMap, AMissionWrittenElsewhereStillFindsItsMap) {
  const auto dir = scratch();
  write(dir / "gap.map", kGapMap);
  const Mission m = parseMission(mission("map: {file: gap.map, cell_size: 1, origin: [-0.5, 0.25]}\n", "[4.6, 2.3]"),
                                 (dir / "m.yaml").string());
  std::filesystem::create_directories(dir / "out");
  saveMission(m, (dir / "out" / "copy.yaml").string());
  const Mission back = loadMission((dir / "out" / "copy.yaml").string());
  ASSERT_TRUE(back.map);
  EXPECT_EQ(back.map->source().file, "../gap.map");
  EXPECT_EQ(back.map->source().origin.x, -0.5);
  EXPECT_EQ(back.tasks[1].position.x, 5.0);  // cell (5, 2)
  EXPECT_EQ(back.tasks[1].position.y, 2.75);
  EXPECT_EQ(back.tasks[1].position.x, m.tasks[1].position.x);
  EXPECT_EQ(back.tasks[1].position.y, m.tasks[1].position.y);
  EXPECT_EQ(missionToYaml(back, (dir / "out").string()), missionToYaml(m, (dir / "out").string()));
}

TEST(MissionMap, TheWarehouseMapReadsAndItsPathsAreDijkstras) {
  const std::string maps = GLOCAL_MAPS_DIR;
  std::string text = mission("map: {file: " + maps + "/warehouse-10-20-10-2-1.map, cell_size: 1}\n", "[150.5, 61.5]");
  text.replace(text.find("[0.2, 0.7]"), 10, "[1.2, 1.7]");  // inside the warehouse's wall
  const Mission m = parseMission(text, "warehouse_test.yaml");
  const GridMap& grid = m.map->map();
  EXPECT_EQ(grid.width, 161);
  EXPECT_EQ(grid.height, 63);
  const double oracle =
      pathLengthsFrom(grid, grid.cellOf(m.agents[0].position))[grid.index(grid.cellOf(m.tasks[1].position))];
  EXPECT_NEAR(travelDistance(m.travel(), m.agents[0].position, m.tasks[1].position), oracle, 1e-9);
  EXPECT_GT(oracle, std::hypot(149.0, 60.0) + 1.0);  // the shelves are in the way
}

// A map_server map (YAML + PGM): resolution and origin from its YAML. 4 x 2 cells of 0.5 m from
// (-1, 2); the image's top row (row 1) "free free occupied free", bottom row all free.
TEST(MissionMap, AMapServerMapGivesItsResolutionAndOrigin) {
  const auto dir = scratch();
  std::ofstream(dir / "lab.pgm") << "P2\n4 2\n255\n254 254 0 254\n254 254 254 254\n";
  write(dir / "lab.yaml",
        "image: lab.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const std::string text =
      "mission: {name: lab, v_max: 1}\ncapabilities: [c]\n"
      "agents:\n  - {name: a0, position: [-0.9, 2.1], capabilities: [c]}\n"
      "tasks:\n  - {name: t0, position: [0.9, 2.9], capability: c, duration: 1}\n"
      "map: {file: lab.yaml}\n";
  const Mission m = parseMission(text, (dir / "m.yaml").string());
  EXPECT_EQ(m.map->source().format, "map_server");
  EXPECT_EQ(m.map->source().cell_size_m, 0.5);
  EXPECT_EQ(m.agents[0].position.x, -0.75);  // cell (0, 0)'s centre
  EXPECT_EQ(m.agents[0].position.y, 2.25);
  EXPECT_EQ(m.tasks[0].position.x, 0.75);  // cell (3, 1)
  EXPECT_EQ(m.tasks[0].position.y, 2.75);
  // (0,0) -> (1,0) -> (2,0) -> (3,0) -> (3,1): four steps of 0.5 m; the diagonal (2,0) -> (3,1)
  // would cut the corner of the occupied (2,1).
  EXPECT_DOUBLE_EQ(travelDistance(m.travel(), m.agents[0].position, m.tasks[0].position), 2.0);
  const std::string on_wall = errorOf(
      "mission: {name: lab}\ncapabilities: [c]\nagents:\n  - {name: a0, position: [-0.9, 2.1], capabilities: [c]}\n"
      "tasks:\n  - {name: t0, position: [0.2, 2.8], capability: c, duration: 1}\nmap: {file: lab.yaml}\n",
      (dir / "m.yaml").string());
  EXPECT_NE(on_wall.find("task t0 stands on cell (2, 1), an obstacle of the map lab.yaml"), std::string::npos)
      << on_wall;
}
