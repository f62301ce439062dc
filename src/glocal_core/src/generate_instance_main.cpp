// glocal_generate: write a seeded benchmark mission (the paper's setup) as mission YAML.
//   glocal_generate --name problem_1 --tasks 50 [--agents 10] [--capabilities 4]
//                   [--failure-margin 3] [--area 1000] [--seed 1] -o FILE.yaml
//                   [--map FILE.map --cell-size 1 [--origin X,Y] [--robot-radius R] | --map FILE.yaml]
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "glocal_core/command_line.h"
#include "glocal_core/instance_generator.h"
#include "glocal_core/mission_error.h"
#include "glocal_core/mission_io.h"
#include "glocal_core/mission_map.h"

namespace {
int bad(const std::string& problem) {
  std::cerr << "glocal_generate: " << problem << "\n";
  return 2;
}
// The map of --map: its format by extension, its path as given (saveMission writes it relative
// to the mission file).
std::shared_ptr<const glocal::GridTravel> loadMap(glocal::MapSource map, const std::string& origin, bool cell_size) {
  map.format = glocal::mapFormatOf(map.file);
  if (map.format.empty())
    throw std::invalid_argument("--map " + map.file + ": the map must be a MovingAI .map or a map_server .yaml");
  if (map.format == "movingai" && !(map.cell_size_m > 0.0))
    throw std::invalid_argument("--cell-size S > 0 is required with a .map");
  if (map.format == "map_server" && cell_size)
    throw std::invalid_argument("--cell-size: a map_server map gives its resolution");
  if (!(map.robot_radius_m >= 0.0)) throw std::invalid_argument("--robot-radius must be >= 0");
  std::istringstream xy(origin);
  char comma = 0;
  if (!(xy >> map.origin.x >> comma >> map.origin.y) || comma != ',' || !xy.eof()) {
    throw std::invalid_argument("--origin " + origin + ": expected X,Y in metres");
  }
  map.path = std::filesystem::absolute(map.file).string();
  try {
    return glocal::loadMissionMap(map, "(glocal_generate)");
  } catch (const glocal::MissionError& e) {
    throw std::invalid_argument(std::string("--map: ") + e.what());
  }
}

bool cell_size_given(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]).rfind("--cell-size", 0) == 0) return true;
  }
  return false;
}
}  // namespace

int main(int argc, char** argv) {
  glocal::InstanceSpec spec;
  std::string out, origin = "0,0";
  glocal::MapSource map;
  map.cell_size_m = 0.0;
  long long agents = spec.agents, tasks = -1, capabilities = spec.capabilities, margin = spec.failure_margin;
  long long seed = static_cast<long long>(spec.seed);
  const int most = std::numeric_limits<int>::max();
  try {
    glocal::CommandLine cli(
        "glocal_generate", "--name NAME --tasks N [options] -o FILE.yaml",
        "Writes a seeded mission of the paper's kind (agents with capabilities, tasks in a square area).");
    cli.text("name", &spec.name, "the mission's name (default: problem)")
        .integer("tasks", &tasks, "tasks (required)", 1, most)
        .integer("agents", &agents, "agents (default: 10)", 1, most)
        .integer("capabilities", &capabilities, "capabilities (default: 4)", 1, most)
        .integer("failure-margin", &margin,
                 "failures the mission must survive: every capability on one more agent (default: 3)", 0, most)
        .real("area", &spec.area_m, "side of the square area [m] (default: 1000)")
        .real("v-max", &spec.v_max, "the robots' speed [m/s] (default: 10)")
        .integer("seed", &seed, "the generator's seed (default: 1)", 0, std::numeric_limits<long long>::max())
        .flag("return-to-start", &spec.return_to_start, "closed tours: every agent ends where it started")
        .text("map", &map.file, "a grid map (MovingAI .map or map_server .yaml): points on its free cells")
        .real("cell-size", &map.cell_size_m, "a .map's cell size [m] (required with a .map)")
        .text("origin", &origin, "a .map's lower-left corner X,Y [m] (default: 0,0)")
        .real("robot-radius", &map.robot_radius_m, "obstacles grow by this [m] (default: 0)")
        .text("output,o", &out, "the mission file to write (required)")
        .epilog("Exit 0 written, 2 bad argument or impossible spec (naming it).");
    if (!cli.parse(argc, argv)) return 0;
    if (tasks < 0) throw std::invalid_argument("--tasks N is required\n" + cli.usageLine());
    if (out.empty()) throw std::invalid_argument("-o FILE.yaml is required\n" + cli.usageLine());
    spec.tasks = static_cast<int>(tasks);
    spec.agents = static_cast<int>(agents);
    spec.capabilities = static_cast<int>(capabilities);
    spec.failure_margin = static_cast<int>(margin);
    spec.seed = static_cast<std::uint64_t>(seed);
    if (!map.file.empty()) spec.map = loadMap(map, origin, cell_size_given(argc, argv));
    const glocal::Mission mission = glocal::generateInstance(spec);
    glocal::saveMission(mission, out);
    std::cout << "glocal_generate: wrote " << out << " (" << mission.agents.size() << " agents, "
              << mission.tasks.size() << " tasks, " << mission.capabilities.size() << " capabilities, seed "
              << spec.seed << ")\n";
    return 0;
  } catch (const std::exception& e) {
    return bad(e.what());
  }
}
