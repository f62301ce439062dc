// glocal_sim: run one mission in-process, without a ROS master (docs/design.md "glocal_sim").
//   glocal_sim MISSION.yaml --approach glocal|planner|agents|adaptive --failures F --seed S
//              [--params OVERLAY.yaml] [--config-dir DIR] [-o RESULT.yaml]
// Reads the same parameter files as the launch (config/ defaults, then the overlay), writes the
// same result file as the environment node and prints one summary line. Exit 2 on bad input
// (naming the file, field and value), 1 if the run itself fails.
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>

#include "glocal_core/atomic_file.h"
#include "glocal_core/bringup_config.h"
#include "glocal_core/command_line.h"
#include "glocal_core/mission_error.h"
#include "glocal_core/mission_io.h"
#include "glocal_core/mission_validation.h"
#include "glocal_core/run_config.h"
#include "glocal_environment/mission_result.h"
#include "glocal_planner/ga_params.h"
#include "glocal_sim/simulator.h"

namespace {

int bad(const std::string& message) {
  std::cerr << "glocal_sim: " << message << "\n";
  return 2;
}

struct Arguments {
  std::string mission_path, overlay, config_dir, output, approach = "glocal", failure_kind;
  long long failures = 0, seed = 1, replan_ticks = 0;
  bool has_replan_ticks = false;
};

// False when only --help was asked for.
bool parseArguments(int argc, char** argv, Arguments& a) {
  glocal::CommandLine cli(
      "glocal_sim", "MISSION.yaml [options]",
      "Runs the mission through the GLocal cores in one process (no ROS master) and writes the\n"
      "result file of the ROS run (identical for the deterministic re-plan model and reply_policy all).");
  cli.positional("MISSION.yaml", &a.mission_path, "mission file")
      .text("approach", &a.approach, "glocal | planner | agents | adaptive (default: glocal)")
      .integer("failures", &a.failures, "failures to inject, fewer than the agents (default: 0)", 0, 1000000)
      .integer("seed", &a.seed, "run seed: failure times and victims, the GA (default: 1)", 0,
               std::numeric_limits<long long>::max())
      .text("failure-kind", &a.failure_kind, "full | partial | mixed (default: environment/failure_kind of the config)")
      .integer("replan-ticks", &a.replan_ticks,
               "ticks a re-plan costs in the deterministic model (default: the config's)", 2, 1000000000,
               &a.has_replan_ticks)
      .text("params", &a.overlay, "overlay parameter file (the layout of config/, keys by namespace)")
      .text("config-dir", &a.config_dir, "the parameter files' folder (default: glocal_bringup's config/)")
      .text("output,o", &a.output, "write the result file here")
      .epilog(
          "Defaults: approach glocal, failures 0, seed 1, config dir glocal_bringup's config/\n"
          "(share/glocal_bringup/config of this binary's devel or install space).\n"
          "Exit 0 done, 1 the run failed, 2 bad input (naming the file, field and value), 4 aborted.");
  return cli.parse(argc, argv);
}

// The run's parameters: config/ (or --config-dir), the overlay, then the options; validated.
glocal::RunConfig loadRun(Arguments& a, const glocal::Mission& mission) {
  if (a.config_dir.empty()) a.config_dir = glocal::bringupConfigDir();
  glocal::RunConfig config = glocal::loadRunConfig(a.config_dir, a.overlay);
  config.approach = glocal::parseApproach("--approach", a.approach);
  // Named as the user typed it (validateEnvironment would name the parameter environment/failures).
  const long long agents = static_cast<long long>(mission.agents.size());
  if (a.failures < 0 || a.failures >= agents) {
    throw std::invalid_argument("--failures = '" + std::to_string(a.failures) + "': must be in [0, " +
                                std::to_string(agents - 1) + "] (fewer than the mission's " + std::to_string(agents) +
                                " agents)");
  }
  config.failures = static_cast<int>(a.failures);
  if (!a.failure_kind.empty()) config.failure_kind = glocal::parseFailureKind("--failure-kind", a.failure_kind);
  if (a.has_replan_ticks) config.replan_ticks = static_cast<int>(a.replan_ticks);
  const std::string unwritable = a.output.empty() ? "" : glocal::unwritableReason(a.output);
  if (!unwritable.empty()) throw std::invalid_argument("-o = '" + a.output + "': cannot be written: " + unwritable);
  config.result_file = a.output;
  glocal::validateSystem(config);
  // The simulator is the lockstep model itself: negotiations and plans take no time in it.
  if (config.time != glocal::TimeMode::Lockstep) {
    throw std::invalid_argument(
        "time = '" + std::string(glocal::name(config.time)) +
        "': glocal_sim runs in lockstep only (wall time needs the ROS nodes: launch time:=wall)");
  }
  glocal::validateAgent(config, mission.agentNames());
  glocal::validateEnvironment(config, mission.agents.size());
  return config;
}

void printSummary(const Arguments& a, const glocal::Mission& mission, const glocal_sim::Simulator& sim, double wall) {
  const auto& r = sim.referee().result();
  std::cout << "glocal_sim: " << mission.name << ": makespan " << r.makespan_ticks << " ticks, " << r.failures.size()
            << " failures (planner " << r.replans_planner << ", agents " << r.replans_agents << "), "
            << sim.referee().world().executions() << " executions, approach " << a.approach << ", seed " << a.seed
            << std::fixed << std::setprecision(2) << ", wall " << wall << " s";  // centiseconds: noise below
  const auto& replans = sim.replanWallTimes();
  if (!replans.empty()) {
    double sum = 0, worst = 0;
    for (double w : replans) {
      sum += w;
      worst = std::max(worst, w);
    }
    std::cout << std::setprecision(3) << ", GA re-plans " << sum / static_cast<double>(replans.size()) << " s mean, "
              << worst << " s max";
  }
  std::cout << (a.output.empty() ? "" : ", result " + a.output) << "\n";
}

int runMission(const Arguments& a, const glocal::Mission& mission, const glocal::RunConfig& config,
               const glocal_planner::GaParams& ga) {
  const auto started = std::chrono::steady_clock::now();
  try {
    glocal_sim::Simulator sim(mission, config, ga, static_cast<std::uint64_t>(a.seed));
    sim.run();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!a.output.empty()) glocal_environment::writeResult(a.output, sim.resultYaml(wall));
    const auto& r = sim.referee().result();
    if (!r.aborted.empty()) {
      std::cerr << "glocal_sim: mission " << mission.name << " cannot be completed: " << r.aborted << "\n";
      return 4;
    }
    printSummary(a, mission, sim, wall);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "glocal_sim: the run failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  glocal::Mission mission;
  glocal::RunConfig config;
  glocal_planner::GaParams ga;
  try {
    if (!parseArguments(argc, argv, args)) return 0;
    mission = glocal::loadMission(args.mission_path);
    config = loadRun(args, mission);
    ga = glocal_planner::loadGaParams(args.config_dir + "/planner.yaml", args.overlay);
    glocal_planner::validateForRun(ga, config);
  } catch (const glocal::MissionError& e) {
    return bad(std::string("bad mission: ") + e.what());
  } catch (const std::exception& e) {
    return bad(e.what());
  }
  return runMission(args, mission, config, ga);
}
