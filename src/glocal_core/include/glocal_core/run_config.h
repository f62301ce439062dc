#pragma once
// Every run-time parameter of the ROS system except the GA's (config/system.yaml, agent.yaml,
// environment.yaml, clock.yaml) as plain values, with the one set of rules that both the nodes
// (after reading the ROS parameter server) and glocal_check (before roslaunch starts any node)
// apply. Keys are named as on the parameter server, relative to the run namespace.
#include <map>
#include <string>
#include <vector>

namespace glocal {

struct RunConfig {
  // system.yaml (run namespace)
  std::string approach = "glocal";          // glocal | planner (launch arg)
  double tick_s = 1.0;                      // [s]
  std::string replan_model = "deterministic";
  int replan_ticks = 5;                     // [ticks]
  // agent.yaml (agent/)
  std::string reply_policy = "all";         // all | first
  double reply_timeout_s = 5.0;             // t_w [s, wall]
  double willingness = 0.0;                 // w_i(t) of every agent, [-1, 1]
  std::map<std::string, double> willingness_by_agent;
  // environment.yaml (environment/)
  int failures = 0;
  double failure_window_low = 0.2;
  double failure_window_high = 0.8;
  int local_repair_ticks = 3;               // [ticks]
  std::string result_file;
  double stall_timeout_s = 60.0;            // [s, wall]
  // clock.yaml (clock/)
  double max_rate_hz = 0.0;                 // [ticks per wall second], 0 = no limit
  std::vector<std::string> clock_observers; // clock/observers: READY awaited before tick 0
};

// Each throws std::invalid_argument "KEY = 'VALUE': why" (KEY as on the parameter server).
void validateSystem(const RunConfig& c);
void validateAgent(const RunConfig& c, const std::vector<std::string>& agent_names);
void validateEnvironment(const RunConfig& c, std::size_t agent_count);
void validateClock(const RunConfig& c);

// The config files of `config_dir`, then `overlay` (may be empty) on top; the run's launch args
// are set by the caller. Throws std::invalid_argument naming the file and key on a bad or
// unknown key, or a wrongly typed value.
RunConfig loadRunConfig(const std::string& config_dir, const std::string& overlay);

}  // namespace glocal
