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
// glocal: negotiate first, the planner as fallback (the paper's rule) | planner: re-plan always |
// agents: the agents allocate the mission themselves and repair every failure locally, never
// calling the planner | adaptive: glocal with a pluggable rule deciding, per failure, whether
// to repair locally or call the planner (agent/replan_strategy). docs/design.md §11.
enum class Approach { Glocal, Planner, Agents, Adaptive };
enum class ReplanModel { Deterministic, Realtime };  // docs/design.md §3
// How the clock runs (`time`, docs/design.md §16): lockstep — a tick waits for every negotiation
// and re-plan (the paper; deterministic) | wall — ticks come every tick_s / time_scale wall
// seconds whatever is under way, so negotiations and re-plans cost real time.
enum class TimeMode { Lockstep, Wall };
// How robots move (`motion`, docs/robots.md): simulated — each agent moves its robot by the
// travel model | navigation — each agent sends its robot move_base goals through actionlib and
// takes its pose from tf (needs time: wall).
enum class Motion { Simulated, Navigation };
enum class ReplyPolicy {
  First,  // the paper: stop at the first check that finds any reply (racy: depends on timing)
  All,    // wait for every live agent's reply (deterministic); t_w still bounds the wait
  // A reproducible model of `first`: every reply is awaited as with `all`, then each is given a
  // seeded arrival delay (run seed, tick, task, responder) and only those that had arrived at the
  // first check that finds any are kept (agent/seeded_reply_delay_s, agent/seeded_check_s).
  FirstSeeded,
};
// What an injected failure takes from its victim (environment/failure_kind): everything (the
// paper), one capability (the victim keeps doing the tasks it still can), or either, drawn.
enum class FailureKind { Full, Partial, Mixed };
// The adaptive approach's rule "repair locally or call the planner" (glocal_agent/replan_strategy.h).
enum class ReplanStrategy { Paper, TaskCount, Makespan, Latency, Lookahead, LookaheadLast };
enum class LookaheadSeed { Own, Planner };
// Where a task won in a negotiation joins the winner's route (agent/won_task_insertion): where it
// lengthens the route least (the default), or at its end (an ablation: docs/research.md).
enum class WonTaskInsertion { Cheapest, Append };
// What a reply's utility is computed from during a negotiation round (agent/reply_state): the
// responder's route as the failure tick's world state shows it (the default: every survivor can
// predict the round), or that route plus the tasks it has won earlier in the round (an ablation;
// the outcome then depends on the order in which the round's negotiations end).
enum class ReplyState { Snapshot, Live };

// Each throws std::invalid_argument "KEY = 'TEXT': must be a | b" (KEY as given).
Approach parseApproach(const std::string& key, const std::string& text);
ReplanModel parseReplanModel(const std::string& key, const std::string& text);
TimeMode parseTimeMode(const std::string& key, const std::string& text);
Motion parseMotion(const std::string& key, const std::string& text);
ReplyPolicy parseReplyPolicy(const std::string& key, const std::string& text);
FailureKind parseFailureKind(const std::string& key, const std::string& text);
ReplanStrategy parseReplanStrategy(const std::string& key, const std::string& text);
WonTaskInsertion parseWonTaskInsertion(const std::string& key, const std::string& text);
ReplyState parseReplyState(const std::string& key, const std::string& text);
// The same, chosen by the type of `into`: what the parameter readers of every format call, so
// that one template there serves every enum.
void parseInto(const std::string& key, const std::string& text, Approach& into);
void parseInto(const std::string& key, const std::string& text, ReplanModel& into);
void parseInto(const std::string& key, const std::string& text, TimeMode& into);
void parseInto(const std::string& key, const std::string& text, Motion& into);
void parseInto(const std::string& key, const std::string& text, ReplyPolicy& into);
void parseInto(const std::string& key, const std::string& text, FailureKind& into);
void parseInto(const std::string& key, const std::string& text, ReplanStrategy& into);
void parseInto(const std::string& key, const std::string& text, WonTaskInsertion& into);
void parseInto(const std::string& key, const std::string& text, LookaheadSeed& into);
void parseInto(const std::string& key, const std::string& text, ReplyState& into);
const char* name(Approach approach);
const char* name(ReplanModel model);
const char* name(TimeMode mode);
const char* name(Motion motion);
const char* name(ReplyPolicy policy);
const char* name(FailureKind kind);
const char* name(ReplanStrategy strategy);
const char* name(WonTaskInsertion insertion);
const char* name(LookaheadSeed seed);
const char* name(ReplyState state);

struct RunConfig {
  // system.yaml (run namespace)
  Approach approach = Approach::Glocal;     // launch arg `approach`
  double tick_s = 1.0;                      // [s]
  ReplanModel replan_model = ReplanModel::Deterministic;
  int replan_ticks = 5;                     // [ticks]
  double message_loss = 0.0;                // fraction of lossy-topic messages each node drops, [0, 1)
  double resend_s = 0.05;                   // [s, wall] before an unanswered message goes again
  double relink_check_s = 2.0;              // [s, wall] between two checks of a node's links (glocal_ros/link_watch.h)
  TimeMode time = TimeMode::Lockstep;       // launch arg `time`
  double time_scale = 1.0;                  // wall: simulated seconds per wall second, > 0
  Motion motion = Motion::Simulated;        // launch arg `motion`
  // agent.yaml (agent/)
  ReplyPolicy reply_policy = ReplyPolicy::All;
  double reply_timeout_s = 5.0;             // t_w [s, wall]
  double willingness = 0.0;                 // w_i(t) of every agent, [-1, 1]
  std::map<std::string, double> willingness_by_agent;
  double heartbeat_period_s = 0.5;          // [s, wall] between two heartbeats
  double help_resend_s = 1.0;               // [s, wall] an unanswered help request goes again
  int replan_retries = 5;                   // re-plan requests after the first, >= 0
  double replan_retry_s = 1.0;              // [s, wall] before the first retry, doubling
  double replan_timeout_s = 60.0;           // [s, wall] a requester waits for its plan
  double seeded_reply_delay_s = 0.01;       // first_seeded: replies arrive uniformly in [0, this) [s, model]
  double seeded_check_s = 0.005;            // first_seeded: the negotiator checks every this [s, model]
  ReplanStrategy replan_strategy = ReplanStrategy::Latency;  // approach adaptive only
  int strategy_max_tasks = 3;               // task_count: repair locally up to this many tasks
  double strategy_max_degradation = 0.1;    // makespan: local repair while <= (1 + this) x current plan's
  int expected_replan_ticks = 5;            // latency, realtime model: a re-plan's expected cost [ticks]
  double strategy_planner_factor = 1.25;    // latency: the planner's result estimated as this x the even spread
  double strategy_lookahead_share = 1.0;    // lookahead: the survivors' GA runs this share of the planner's generations
  LookaheadSeed strategy_lookahead_seed = LookaheadSeed::Own;  // lookahead: its GA's seed
  WonTaskInsertion won_task_insertion = WonTaskInsertion::Cheapest;
  ReplyState reply_state = ReplyState::Snapshot;
  int goal_failures = 3;        // navigation: goals failing in a row that fail the robot, >= 1
  double pose_timeout_s = 5.0;  // navigation: [s, wall] without a new tf pose while driving
  // environment.yaml (environment/)
  int failures = 0;
  FailureKind failure_kind = FailureKind::Full;  // launch arg `failure_kind`
  double failure_window_low = 0.2;
  double failure_window_high = 0.8;
  int local_repair_ticks = 3;               // [ticks]
  std::string result_file;
  double stall_timeout_s = 60.0;            // [s, wall]
  double agent_timeout_s = 5.0;             // [s, wall] of silence that makes an agent hung
  int world_keyframe_period_ticks = 100;    // [ticks] between two keyframes on world_update, >= 1
  // clock.yaml (clock/)
  double max_rate_hz = 0.0;                 // [ticks per wall second], 0 = no limit
  std::vector<std::string> clock_observers; // clock/observers: READY awaited before tick 0

  // w_i(t) of `agent`: its willingness_by_agent entry, else willingness.
  // Approach adaptive with a rule whose agents run the planner's GA to predict it (lookahead,
  // lookahead_last).
  bool predictsThePlanner() const {
    return approach == Approach::Adaptive &&
           (replan_strategy == ReplanStrategy::Lookahead || replan_strategy == ReplanStrategy::LookaheadLast);
  }
  double dispositionOf(const std::string& agent) const {
    const auto own = willingness_by_agent.find(agent);
    return own != willingness_by_agent.end() ? own->second : willingness;
  }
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
  visit("relink_check_s", c.relink_check_s);
  visit("time", c.time);
  visit("time_scale", c.time_scale);
  visit("motion", c.motion);
}
template <typename Visit>
void visitAgentParams(RunConfig& c, Visit&& visit) {
  visit("reply_policy", c.reply_policy);
  visit("reply_timeout_s", c.reply_timeout_s);
  visit("willingness", c.willingness);
  visit("willingness_by_agent", c.willingness_by_agent);
  visit("heartbeat_period_s", c.heartbeat_period_s);
  visit("help_resend_s", c.help_resend_s);
  visit("replan_retries", c.replan_retries);
  visit("replan_retry_s", c.replan_retry_s);
  visit("replan_timeout_s", c.replan_timeout_s);
  visit("seeded_reply_delay_s", c.seeded_reply_delay_s);
  visit("seeded_check_s", c.seeded_check_s);
  visit("replan_strategy", c.replan_strategy);
  visit("strategy_max_tasks", c.strategy_max_tasks);
  visit("strategy_max_degradation", c.strategy_max_degradation);
  visit("expected_replan_ticks", c.expected_replan_ticks);
  visit("strategy_planner_factor", c.strategy_planner_factor);
  visit("strategy_lookahead_share", c.strategy_lookahead_share);
  visit("strategy_lookahead_seed", c.strategy_lookahead_seed);
  visit("won_task_insertion", c.won_task_insertion);
  visit("reply_state", c.reply_state);
  visit("goal_failures", c.goal_failures);
  visit("pose_timeout_s", c.pose_timeout_s);
}
template <typename Visit>
void visitEnvironmentParams(RunConfig& c, Visit&& visit) {
  visit("failures", c.failures);
  visit("failure_kind", c.failure_kind);
  visit("failure_window_low", c.failure_window_low);
  visit("failure_window_high", c.failure_window_high);
  visit("local_repair_ticks", c.local_repair_ticks);
  visit("result_file", c.result_file);
  visit("stall_timeout_s", c.stall_timeout_s);
  visit("agent_timeout_s", c.agent_timeout_s);
  visit("world_keyframe_period_ticks", c.world_keyframe_period_ticks);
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
