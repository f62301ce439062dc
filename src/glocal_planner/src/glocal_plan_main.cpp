// glocal_plan: plan a mission with the GA, no ROS master needed (docs/design.md §4–6, docs/file-formats.md, "Plan".
//   glocal_plan MISSION.yaml|FILE.tsp|ECTSP_FOLDER [--agents M] [-o PLAN.yaml] [--seed N] [--population P]
//               [--generations G] [--time-limit S] [--mode paper|enhanced] [--config PLANNER.yaml]
// Exit 0 with one summary line; exit 2 on a bad mission, parameter or argument.
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>

#include "glocal_core/bringup_config.h"
#include "glocal_core/command_line.h"
#include "glocal_core/mission_error.h"
#include "glocal_core/mission_io.h"
#include "glocal_core/mission_validation.h"
#include "glocal_core/plan.h"
#include "glocal_core/planning_problem.h"
#include "glocal_planner/genetic_planner.h"

namespace {

constexpr int kBadInput = 2;

struct Arguments {
  std::string mission;
  std::string output;
  std::string config;  // empty: planner.yaml of glocal_bringup's config/
  long long tsp_agents = 0;
  bool has_seed = false, has_population = false, has_generations = false, has_time_limit = false;
  long long seed = 0, population = 0, generations = 0;
  double time_limit_s = 0.0;
  std::string mode;
};

glocal::CommandLine commandLine(Arguments& a) {
  glocal::CommandLine cli(
      "glocal_plan", "MISSION.yaml|FILE.tsp|ECTSP_FOLDER [options]",
      "Plans the mission with the GA (no ROS master) and prints one summary line; -o writes the plan.");
  cli.positional("MISSION", &a.mission, "mission file")
      .text("output,o", &a.output, "write the plan file here (docs/file-formats.md, \"Plan\")")
      .integer("agents", &a.tsp_agents, "salespeople of a .tsp file (only for .tsp)", 1, 100000)
      .integer("seed", &a.seed, "the GA's seed (default: planner.yaml's)", 0, std::numeric_limits<long long>::max(),
               &a.has_seed)
      .integer("population", &a.population, "population size (default: planner.yaml's)", 1, 100000000,
               &a.has_population)
      .integer("generations", &a.generations, "generations (default: planner.yaml's)", 0, 1000000000,
               &a.has_generations)
      .real("time-limit", &a.time_limit_s, "seconds the search may take, 0 = none (default: planner.yaml's)",
            &a.has_time_limit)
      .text("mode", &a.mode, "paper | enhanced (default: planner.yaml's)")
      .text("config", &a.config, "the GA's parameter file (default: glocal_bringup's config/planner.yaml)")
      .epilog("Exit 0 planned, 2 bad mission, parameter or argument (naming the file, field and value).");
  return cli;
}

// false: --help was asked for (printed).
bool parse(int argc, char** argv, Arguments& a) {
  if (!commandLine(a).parse(argc, argv)) return false;
  const bool tsp = a.mission.size() > 4 && a.mission.compare(a.mission.size() - 4, 4, ".tsp") == 0;
  if (tsp && a.tsp_agents < 1) throw std::invalid_argument("a .tsp mission needs --agents M (M >= 1)");
  if (!tsp && a.tsp_agents != 0) throw std::invalid_argument("--agents only applies to .tsp files");
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  glocal_planner::GaParams params;
  glocal::Mission mission;
  try {
    if (!parse(argc, argv, args)) return 0;
    if (args.config.empty()) args.config = glocal::bringupConfigDir() + "/planner.yaml";
    params = glocal_planner::loadGaParams(args.config);
    if (args.has_seed) params.seed = static_cast<std::uint64_t>(args.seed);
    if (args.has_population) params.population = static_cast<int>(args.population);
    if (args.has_generations) params.generations = static_cast<int>(args.generations);
    if (args.has_time_limit) params.time_limit_s = args.time_limit_s;
    if (!args.mode.empty()) params.mode = args.mode;
    glocal_planner::validate(params, "command line");
    mission = glocal::loadMissionOrTsplib(args.mission, static_cast<int>(args.tsp_agents));
  } catch (const glocal::MissionError& e) {
    std::cerr << "glocal_plan: bad mission: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "glocal_plan: " << e.what() << "\n";
    return kBadInput;
  }

  const glocal::PlanningProblem problem = glocal::initialProblem(mission);
  const glocal_planner::GeneticPlanner planner(params);
  const glocal_planner::PlanResult result = planner.plan(problem);
  const glocal::PlannerInfo info{params.population, result.generations, params.seed, result.wall_time_s, params.mode};
  const glocal::Plan plan = glocal::planFromRoutes(mission, problem, result.routes, info);
  if (!args.output.empty()) {
    try {
      glocal::savePlan(mission, plan, args.output);
    } catch (const std::exception& e) {
      std::cerr << "glocal_plan: " << e.what() << "\n";
      return 1;
    }
  }
  std::cout << std::fixed << std::setprecision(2) << "glocal_plan: " << mission.name << ": makespan "
            << plan.makespan_s << " s, objective " << plan.objective << " (best initial " << result.best_initial_objective << "), "
            << mission.tasks.size() << " tasks, " << mission.agents.size() << " agents, " << result.generations
            << (params.mode == "enhanced" ? " iterations" : " generations") << ", population " << params.population << ", seed " << params.seed << ", mode "
            << params.mode << ", wall " << std::setprecision(3) << result.wall_time_s << " s"
            << (args.output.empty() ? "" : ", plan " + args.output) << "\n";
  return 0;
}
