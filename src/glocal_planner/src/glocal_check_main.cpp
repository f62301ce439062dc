// glocal_check: validate a run's inputs before any node starts. Used by launch/benchmark.launch
// through a `command` parameter, so a bad mission or parameter ends roslaunch with a non-zero
// exit and this message, instead of a node dying later.
//   glocal_check MISSION.yaml --agents N --failures F --approach glocal|planner|agents|adaptive
//                [--failure-kind full|partial|mixed] [--replan-ticks N] [--config-dir DIR] [--overlay FILE]
// With --config-dir, every parameter file of DIR (system, agent, environment, clock, planner)
// plus the overlay is checked with the same rules the nodes apply.
// Prints the mission name on success (the value of the launch parameter), exit 2 otherwise.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>

#include "glocal_core/command_line.h"
#include "glocal_core/mission_error.h"
#include "glocal_core/mission_io.h"
#include "glocal_core/mission_validation.h"
#include "glocal_core/run_config.h"
#include "glocal_planner/ga_params.h"

namespace {
int fail(const std::string& message) {
  std::cerr << "glocal_check: " << message << "\n";
  return 2;
}

}  // namespace

namespace {

// launch/agents.launch starts agent_0 .. agent_<N-1> (`agents` of them; -1: not checked): the
// mission must have as many, with those names.
void checkAgents(const glocal::Mission& mission, const std::string& path, long long agents) {
  if (agents < 0) return;
  const std::string n = std::to_string(mission.agents.size());
  if (agents != static_cast<long long>(mission.agents.size())) {
    throw std::invalid_argument("launch arg agents = '" + std::to_string(agents) + "': mission " + path + " has " + n +
                                " agents (pass agents:=" + n + ")");
  }
  for (std::size_t i = 0; i < mission.agents.size(); ++i) {
    const std::string expected = "agent_" + std::to_string(i);
    if (mission.agents[i].name != expected) {
      throw std::invalid_argument(path + ": agents[" + std::to_string(i) + "].name = '" + mission.agents[i].name +
                                  "': the launch starts agent nodes named agent_0, agent_1, ...; expected '" +
                                  expected + "'");
    }
  }
}

int parseReplanTicks(const std::string& text) {
  std::size_t used = 0;
  int ticks = -1;
  try {
    ticks = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || ticks < 2) {
    throw std::invalid_argument("launch arg replan_ticks = '" + text + "': must be an integer >= 2");
  }
  return ticks;
}

// The launch args time, time_scale and motion (empty: the config's), as benchmark.launch sets them: wall
// time brings the real-time re-plan model with it.
void applyTimeArgs(glocal::RunConfig& c, const std::string& time, const std::string& time_scale,
                   const std::string& motion) {
  if (!motion.empty()) c.motion = glocal::parseMotion("launch arg motion", motion);
  if (!time.empty()) c.time = glocal::parseTimeMode("launch arg time", time);
  if (c.time == glocal::TimeMode::Wall && !time.empty()) c.replan_model = glocal::ReplanModel::Realtime;
  if (time_scale.empty()) return;
  std::size_t used = 0;
  try {
    c.time_scale = std::stod(time_scale, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != time_scale.size() || !(c.time_scale > 0) || !std::isfinite(c.time_scale)) {
    throw std::invalid_argument("launch arg time_scale = '" + time_scale + "': must be a number > 0");
  }
}

// Every parameter file by the nodes' own rules.
void checkConfig(const glocal::RunConfig& c, const glocal::Mission& mission, const std::string& config_dir,
                 const std::string& overlay) {
  glocal::validateSystem(c);
  glocal::validateAgent(c, mission.agentNames());
  glocal::validateEnvironment(c, mission.agents.size());
  glocal::validateClock(c);
  glocal_planner::validateForRun(glocal_planner::loadGaParams(config_dir + "/planner.yaml", overlay), c);
}

}  // namespace

int main(int argc, char** argv) {
  std::string mission_path, config_dir, overlay, approach = "glocal", failure_kind, replan_ticks, time, time_scale,
                                                 motion;
  long long agents = -1, failures = 0;
  try {
    glocal::CommandLine cli(
        "glocal_check", "MISSION.yaml [options]",
        "Validates a run's inputs before any node starts (launch/benchmark.launch calls it): the mission,\n"
        "the agent count and names, the failure count, and with --config-dir every parameter file of DIR\n"
        "(system, agent, environment, clock, planner) plus the overlay, by the nodes' own rules.");
    const long long most = std::numeric_limits<long long>::max();
    cli.positional("MISSION.yaml", &mission_path, "mission file")
        .integer("agents", &agents, "agent nodes the launch starts (agent_0 ...); the mission must have as many", 0,
                 most)
        .integer("failures", &failures, "failures to inject (fewer than the agents)",
                 std::numeric_limits<long long>::min(), most)
        .text("approach", &approach, "glocal | planner | agents | adaptive (default: glocal)")
        .text("failure-kind", &failure_kind, "full | partial | mixed; empty = the config's")
        .text("replan-ticks", &replan_ticks, "ticks a re-plan costs (>= 2); empty = the config's")
        .text("time", &time, "lockstep | wall; empty = the config's")
        .text("time-scale", &time_scale, "wall time: simulated seconds per wall second; empty = the config's")
        .text("motion", &motion, "simulated | navigation; empty = the config's")
        .text("config-dir", &config_dir, "check every parameter file of this folder too")
        .text("overlay", &overlay, "an overlay parameter file on top of them")
        .epilog("Prints the mission name and exits 0; exit 2 with a message naming file, field and value otherwise.");
    if (!cli.parse(argc, argv)) return 0;
    const glocal::Mission mission = glocal::loadMission(mission_path);
    checkAgents(mission, mission_path, agents);
    if (failures < 0 || failures >= static_cast<long long>(mission.agents.size())) {
      return fail("launch arg failures = '" + std::to_string(failures) + "': must be in [0, " +
                  std::to_string(mission.agents.size() - 1) + "]");
    }
    const glocal::Approach parsed = glocal::parseApproach("launch arg approach", approach);
    if (!failure_kind.empty()) glocal::parseFailureKind("launch arg failure_kind", failure_kind);
    const int ticks = replan_ticks.empty() ? -1 : parseReplanTicks(replan_ticks);
    if (!config_dir.empty()) {
      glocal::RunConfig c = glocal::loadRunConfig(config_dir, overlay);
      c.approach = parsed;
      c.failures = static_cast<int>(failures);
      if (!failure_kind.empty()) c.failure_kind = glocal::parseFailureKind("launch arg failure_kind", failure_kind);
      if (ticks >= 0) c.replan_ticks = ticks;
      applyTimeArgs(c, time, time_scale, motion);
      checkConfig(c, mission, config_dir, overlay);
    }
    std::cout << mission.name;
    return 0;
  } catch (const glocal::MissionError& e) {
    return fail(std::string("bad mission: ") + e.what());
  } catch (const YAML::Exception& e) {
    return fail("bad overlay " + overlay + ": " + e.what());
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
