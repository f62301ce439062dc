// glocal_plan: plan a mission with the GA, no ROS master needed (docs/design.md §4–6, docs/file-formats.md, "Plan".
//   glocal_plan MISSION.yaml|FILE.tsp|ECTSP_FOLDER [--agents M] [-o PLAN.yaml] [--seed N] [--population P]
//               [--generations G] [--time-limit S] [--mode paper|enhanced] [--config PLANNER.yaml]
// Exit 0 with one summary line; exit 2 on a bad mission, parameter or argument.
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <string>

#include "glocal_core/bringup_config.h"
#include "glocal_core/cli_args.h"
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
  int tsp_agents = 0;
  bool has_seed = false, has_population = false, has_generations = false, has_time_limit = false, has_mode = false;
  std::uint64_t seed = 0;
  int population = 0, generations = 0;
  double time_limit_s = 0.0;
  std::string mode;
};

const char* kUsage =
    "usage: glocal_plan MISSION.yaml|FILE.tsp|ECTSP_FOLDER [--agents M] [-o PLAN.yaml] [--seed N] [--population P]\n"
    "                   [--generations G] [--time-limit S] [--mode paper|enhanced] [--config PLANNER.yaml]\n";

long long integer(const std::string& flag, const std::string& text) { return glocal::integerArg(flag, text); }
double real(const std::string& flag, const std::string& text) { return glocal::realArg(flag, text); }

Arguments parse(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
      return argv[++i];
    };
    if (flag == "-h" || flag == "--help") {
      std::cout << kUsage;
      std::exit(0);
    } else if (flag == "-o" || flag == "--output") {
      a.output = value();
    } else if (flag == "--agents") {
      a.tsp_agents = static_cast<int>(integer(flag, value()));
    } else if (flag == "--seed") {
      const long long s = integer(flag, value());
      if (s < 0) throw std::invalid_argument("--seed must be >= 0, got " + std::to_string(s));
      a.seed = static_cast<std::uint64_t>(s);
      a.has_seed = true;
    } else if (flag == "--population") {
      a.population = static_cast<int>(integer(flag, value()));
      a.has_population = true;
    } else if (flag == "--generations") {
      a.generations = static_cast<int>(integer(flag, value()));
      a.has_generations = true;
    } else if (flag == "--time-limit") {
      a.time_limit_s = real(flag, value());
      a.has_time_limit = true;
    } else if (flag == "--mode") {
      a.mode = value();
      a.has_mode = true;
    } else if (flag == "--config") {
      a.config = value();
    } else if (!flag.empty() && flag[0] == '-') {
      throw std::invalid_argument("unknown option '" + flag + "'");
    } else if (a.mission.empty()) {
      a.mission = flag;
    } else {
      throw std::invalid_argument("more than one mission file given ('" + a.mission + "', '" + flag + "')");
    }
  }
  if (a.mission.empty()) throw std::invalid_argument("no mission file given");
  const bool tsp = a.mission.size() > 4 && a.mission.compare(a.mission.size() - 4, 4, ".tsp") == 0;
  if (tsp && a.tsp_agents < 1) throw std::invalid_argument("a .tsp mission needs --agents M (M >= 1)");
  if (!tsp && a.tsp_agents != 0) throw std::invalid_argument("--agents only applies to .tsp files");
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  glocal_planner::GaParams params;
  glocal::Mission mission;
  try {
    args = parse(argc, argv);
    if (args.config.empty()) args.config = glocal::bringupConfigDir() + "/planner.yaml";
    params = glocal_planner::loadGaParams(args.config);
    if (args.has_seed) params.seed = args.seed;
    if (args.has_population) params.population = args.population;
    if (args.has_generations) params.generations = args.generations;
    if (args.has_time_limit) params.time_limit_s = args.time_limit_s;
    if (args.has_mode) params.mode = args.mode;
    glocal_planner::validate(params, "command line");
    mission = glocal::loadMissionOrTsplib(args.mission, args.tsp_agents);
  } catch (const glocal::MissionError& e) {
    std::cerr << "glocal_plan: bad mission: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "glocal_plan: " << e.what() << "\n" << kUsage;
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
