#pragma once
// Every run-time parameter of the ROS system except the GA's (config/system.yaml, agent.yaml,
// environment.yaml, clock.yaml) as plain values, with the one set of rules that both the nodes
// (after reading the ROS parameter server) and glocal_check (before roslaunch starts any node)
// apply. Keys are named as on the parameter server, relative to the run namespace.
#include <map>
#include <string>
#include <vector>

namespace glocal {

// The enum-like settings, parsed once where they are read (YAML file or parameter server).
enum class Approach { Glocal, Planner };            // negotiate first, planner as fallback | re-plan always
enum class ReplanModel { Deterministic, Realtime };  // docs/design.md §3
enum class ReplyPolicy {
  First,  // the paper: stop at the first check that finds any reply (racy: depends on timing)
  All,    // wait for every live agent's reply (deterministic); t_w still bounds the wait
};

// Each throws std::invalid_argument "KEY = 'TEXT': must be a | b" (KEY as given).
Approach parseApproach(const std::string& key, const std::string& text);
ReplanModel parseReplanModel(const std::string& key, const std::string& text);
ReplyPolicy parseReplyPolicy(const std::string& key, const std::string& text);
const char* name(Approach approach);
const char* name(ReplanModel model);
const char* name(ReplyPolicy policy);

struct RunConfig {
  // system.yaml (run namespace)
  Approach approach = Approach::Glocal;     // launch arg `approach`
  double tick_s = 1.0;                      // [s]
  ReplanModel replan_model = ReplanModel::Deterministic;
  int replan_ticks = 5;                     // [ticks]
  double message_loss = 0.0;                // fraction of lossy-topic messages each node drops, [0, 1)
  double resend_s = 0.05;                   // [s, wall] before an unanswered message goes again
  // agent.yaml (agent/)
  ReplyPolicy reply_policy = ReplyPolicy::All;
  double reply_timeout_s = 5.0;             // t_w [s, wall]
  double willingness = 0.0;                 // w_i(t) of every agent, [-1, 1]
  std::map<std::string, double> willingness_by_agent;
  double heartbeat_period_s = 0.5;          // [s, wall] between two heartbeats
  int replan_retries = 5;                   // re-plan requests after the first, >= 0
  double replan_retry_s = 1.0;              // [s, wall] before the first retry, doubling
  double replan_timeout_s = 60.0;           // [s, wall] a requester waits for its plan
  // environment.yaml (environment/)
  int failures = 0;
  double failure_window_low = 0.2;
  double failure_window_high = 0.8;
  int local_repair_ticks = 3;               // [ticks]
  std::string result_file;
  double stall_timeout_s = 60.0;            // [s, wall]
  double agent_timeout_s = 5.0;             // [s, wall] of silence that makes an agent hung
  // clock.yaml (clock/)
  double max_rate_hz = 0.0;                 // [ticks per wall second], 0 = no limit
  std::vector<std::string> clock_observers; // clock/observers: READY awaited before tick 0
};

// The parameter tables: every key of a section (as in its defaults file) with the member it
// sets. The YAML reader below and the nodes' parameter-server reader (glocal_ros) walk the same
// tables, so each key is named once. `visit(key, member)` is called in file order.
template <typename Visit>
void visitSystemParams(RunConfig& c, Visit&& visit) {
  visit("tick_s", c.tick_s);
  visit("replan_model", c.replan_model);
  visit("replan_ticks", c.replan_ticks);
  visit("message_loss", c.message_loss);
  visit("resend_s", c.resend_s);
}
template <typename Visit>
void visitAgentParams(RunConfig& c, Visit&& visit) {
  visit("reply_policy", c.reply_policy);
  visit("reply_timeout_s", c.reply_timeout_s);
  visit("willingness", c.willingness);
  visit("willingness_by_agent", c.willingness_by_agent);
  visit("heartbeat_period_s", c.heartbeat_period_s);
  visit("replan_retries", c.replan_retries);
  visit("replan_retry_s", c.replan_retry_s);
  visit("replan_timeout_s", c.replan_timeout_s);
}
template <typename Visit>
void visitEnvironmentParams(RunConfig& c, Visit&& visit) {
  visit("failures", c.failures);
  visit("failure_window_low", c.failure_window_low);
  visit("failure_window_high", c.failure_window_high);
  visit("local_repair_ticks", c.local_repair_ticks);
  visit("result_file", c.result_file);
  visit("stall_timeout_s", c.stall_timeout_s);
  visit("agent_timeout_s", c.agent_timeout_s);
}
template <typename Visit>
void visitClockParams(RunConfig& c, Visit&& visit) {
  visit("max_rate_hz", c.max_rate_hz);
  visit("observers", c.clock_observers);
}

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
