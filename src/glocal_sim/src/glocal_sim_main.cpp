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

}  // namespace

int main(int argc, char** argv) {
  std::string mission_path, overlay, config_dir, output, approach = "glocal";
  long long failures = 0, seed = 1, replan_ticks = 0;
  bool has_replan_ticks = false;
  std::string failure_kind;
  glocal::Mission mission;
  glocal::RunConfig config;
  glocal_planner::GaParams ga;
  try {
    glocal::CommandLine cli(
        "glocal_sim", "MISSION.yaml [options]",
        "Runs the mission through the GLocal cores in one process (no ROS master) and writes the\n"
        "result file of the ROS run (identical for the deterministic re-plan model and reply_policy all).");
    cli.positional("MISSION.yaml", &mission_path, "mission file")
        .text("approach", &approach, "glocal | planner | agents | adaptive (default: glocal)")
        .integer("failures", &failures, "failures to inject, fewer than the agents (default: 0)", 0, 1000000)
        .integer("seed", &seed, "run seed: failure times and victims, the GA (default: 1)", 0,
                 std::numeric_limits<long long>::max())
        .text("failure-kind", &failure_kind, "full | partial | mixed (default: environment/failure_kind of the config)")
        .integer("replan-ticks", &replan_ticks,
                 "ticks a re-plan costs in the deterministic model (default: the config's)", 2, 1000000000,
                 &has_replan_ticks)
        .text("params", &overlay, "overlay parameter file (the layout of config/, keys by namespace)")
        .text("config-dir", &config_dir, "the parameter files' folder (default: glocal_bringup's config/)")
        .text("output,o", &output, "write the result file here")
        .epilog(
            "Defaults: approach glocal, failures 0, seed 1, config dir glocal_bringup's config/\n"
            "(share/glocal_bringup/config of this binary's devel or install space).\n"
            "Exit 0 done, 1 the run failed, 2 bad input (naming the file, field and value), 4 aborted.");
    if (!cli.parse(argc, argv)) return 0;
    mission = glocal::loadMission(mission_path);
    if (config_dir.empty()) config_dir = glocal::bringupConfigDir();
    config = glocal::loadRunConfig(config_dir, overlay);
    config.approach = glocal::parseApproach("--approach", approach);
    // Named as the user typed it (validateEnvironment would name the parameter environment/failures).
    const long long agents = static_cast<long long>(mission.agents.size());
    if (failures < 0 || failures >= agents) {
      throw std::invalid_argument("--failures = '" + std::to_string(failures) + "': must be in [0, " +
                                  std::to_string(agents - 1) + "] (fewer than the mission's " + std::to_string(agents) +
                                  " agents)");
    }
    config.failures = static_cast<int>(failures);
    if (!failure_kind.empty()) config.failure_kind = glocal::parseFailureKind("--failure-kind", failure_kind);
    if (has_replan_ticks) config.replan_ticks = static_cast<int>(replan_ticks);
    config.result_file = output;
    glocal::validateSystem(config);
    glocal::validateAgent(config, mission.agentNames());
    glocal::validateEnvironment(config, mission.agents.size());
    ga = glocal_planner::loadGaParams(config_dir + "/planner.yaml", overlay);
  } catch (const glocal::MissionError& e) {
    return bad(std::string("bad mission: ") + e.what());
  } catch (const std::exception& e) {
    return bad(e.what());
  }

  const auto started = std::chrono::steady_clock::now();
  try {
    glocal_sim::Simulator sim(mission, config, ga, static_cast<std::uint64_t>(seed));
    sim.run();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!output.empty()) glocal_environment::writeResult(output, sim.resultYaml(wall));
    const auto& r = sim.referee().result();
    if (!r.aborted.empty()) {
      std::cerr << "glocal_sim: mission " << mission.name << " cannot be completed: " << r.aborted << "\n";
      return 4;
    }
    std::cout << "glocal_sim: " << mission.name << ": makespan " << r.makespan_ticks << " ticks, "
              << r.failures.size() << " failures (planner " << r.replans_planner << ", agents " << r.replans_agents
              << "), " << sim.referee().world().executions() << " executions, approach " << approach << ", seed "
              << seed << std::fixed << std::setprecision(2) << ", wall " << wall << " s";  // centiseconds: noise below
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
    std::cout << (output.empty() ? "" : ", result " + output) << "\n";
    return 0;
  } catch (const glocal::MissionError& e) {
    std::cerr << "glocal_sim: the run failed: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "glocal_sim: the run failed: " << e.what() << "\n";
    return 1;
  }
}
