// glocal_generate: write a seeded benchmark mission (the paper's setup) as mission YAML.
//   glocal_generate --name problem_1 --tasks 50 [--agents 10] [--capabilities 4]
//                   [--failure-margin 3] [--area 1000] [--seed 1] -o FILE.yaml
#include <cstdlib>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>

#include "glocal_core/command_line.h"
#include "glocal_core/instance_generator.h"
#include "glocal_core/mission_io.h"

namespace {
int bad(const std::string& problem) {
  std::cerr << "glocal_generate: " << problem << "\n";
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  glocal::InstanceSpec spec;
  std::string out;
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
        .integer("seed", &seed, "the generator's seed (default: 1)", 0, std::numeric_limits<long long>::max())
        .flag("return-to-start", &spec.return_to_start, "closed tours: every agent ends where it started")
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
