// glocal_path_table: a benchmark (not a test) of the shortest-path table a mission on a grid map
// needs: N points on random free cells (seeded), one search per point, the table's build time and
// memory, and how many pairs are reachable.
//   glocal_path_table MAP (--movingai CELL_M | --map-server) [--points 1000] [--radius 0] [--seed 1]
//   glocal_path_table --mission MISSION.yaml   (the planner's travel table of a mission on a map:
//                                              fields of the travel model, grid_travel.h)
#include <chrono>
#include <iomanip>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>

#include "glocal_core/command_line.h"
#include "glocal_core/grid_map.h"
#include "glocal_core/grid_paths.h"
#include "glocal_core/grid_travel.h"
#include "glocal_core/mission_io.h"
#include "glocal_core/planning_problem.h"
#include "glocal_core/rng.h"
#include "glocal_core/travel_table.h"

namespace {
// The travel table the planner builds for the mission's first plan, and what it costs.
int missionTable(const std::string& file) {
  const auto t0 = std::chrono::steady_clock::now();
  const glocal::Mission mission = glocal::loadMission(file);
  if (!mission.map) throw std::invalid_argument(file + ": the mission names no map");
  const glocal::PlanningProblem problem = glocal::initialProblem(mission);
  const auto t1 = std::chrono::steady_clock::now();
  const glocal::TravelTable table(problem);
  const auto t2 = std::chrono::steady_clock::now();
  const glocal::TravelTable again(problem);  // every field cached now: what a re-plan pays
  const auto t3 = std::chrono::steady_clock::now();
  const std::size_t nodes = problem.tasks.size() + 2 * problem.agents.size();
  const double field_mib = static_cast<double>(mission.map->map().blocked.size() * sizeof(double)) / (1024.0 * 1024.0);
  std::cout << std::fixed << std::setprecision(3) << "glocal_path_table: " << file << ": " << problem.tasks.size()
            << " tasks, " << problem.agents.size() << " agents, " << nodes << " nodes: travel table built in "
            << std::chrono::duration<double>(t2 - t1).count()
            << " s (again, fields cached: " << std::chrono::duration<double>(t3 - t2).count()
            << " s; mission and map read in " << std::chrono::duration<double>(t1 - t0).count() << " s), table "
            << static_cast<double>(nodes * nodes * sizeof(double)) / (1024.0 * 1024.0) << " MiB, fields "
            << field_mib * static_cast<double>(nodes) << " MiB at most (" << field_mib * 1024.0 << " KiB each)\n";
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  std::string path, mission;
  double cell_m = 0.0, radius_m = 0.0;
  bool map_server = false;
  long long points = 1000, seed = 1;
  try {
    glocal::CommandLine cli("glocal_path_table", "MAP (--movingai CELL_M | --map-server) [options]",
                            "Builds the shortest-path table of N random free cells of a map and prints its cost.");
    cli.positional("map", &path, "the map file (.map, or map_server's .yaml); not with --mission", true)
        .text("mission", &mission, "instead: the travel table of this mission (it names its map)")
        .real("movingai", &cell_m, "a MovingAI .map with this cell size [m]")
        .flag("map-server", &map_server, "a map_server YAML + PGM map")
        .real("radius", &radius_m, "robot radius to inflate by [m] (default: 0)")
        .integer("points", &points, "random free cells to connect (default: 1000)", 1, 1000000)
        .integer("seed", &seed, "seed of the cells (default: 1)", 0, std::numeric_limits<long long>::max())
        .epilog("Exit 0 printed, 2 bad argument or map (naming it).");
    if (!cli.parse(argc, argv)) return 0;
    if (!mission.empty()) return missionTable(mission);
    if (path.empty()) throw std::invalid_argument("give a MAP or --mission MISSION.yaml");
    if (map_server == (cell_m > 0))
      throw std::invalid_argument("give exactly one of --movingai CELL_M and --map-server");
    const auto t0 = std::chrono::steady_clock::now();
    const glocal::GridMap read =
        map_server ? glocal::readMapServerMap(path) : glocal::readMovingAiMap(path, cell_m, {});
    const glocal::GridMap map = glocal::inflate(read, radius_m);
    std::vector<glocal::GridCell> free_cells;
    for (int row = 0; row < map.height; ++row) {
      for (int col = 0; col < map.width; ++col) {
        if (map.free({col, row})) free_cells.push_back({col, row});
      }
    }
    if (free_cells.empty()) throw std::invalid_argument(path + ": no free cell");
    glocal::Rng rng(static_cast<std::uint64_t>(seed));
    std::vector<glocal::GridCell> chosen;
    for (long long i = 0; i < points; ++i)
      chosen.push_back(free_cells[rng.below(static_cast<std::uint32_t>(free_cells.size()))]);
    const auto t1 = std::chrono::steady_clock::now();
    const glocal::PathTable table = glocal::pathTable(map, chosen);
    const auto t2 = std::chrono::steady_clock::now();
    std::size_t reachable = 0;
    for (double d : table.length) reachable += d != glocal::kUnreachable;
    std::cout << std::fixed << std::setprecision(3) << "glocal_path_table: " << path << ": " << map.width << " x "
              << map.height << " cells (" << free_cells.size() << " free), " << points << " points: table built in "
              << std::chrono::duration<double>(t2 - t1).count() << " s (map read in "
              << std::chrono::duration<double>(t1 - t0).count() << " s), "
              << static_cast<double>(table.length.size() * sizeof(double)) / (1024.0 * 1024.0) << " MiB, " << reachable
              << " of " << table.length.size() << " pairs reachable\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "glocal_path_table: " << e.what() << "\n";
    return 2;
  }
}
