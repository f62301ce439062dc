#include "glocal_core/run_config.h"

#include "glocal_core/atomic_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "glocal_core/number_format.h"

namespace glocal {

namespace {
[[noreturn]] void bad(const std::string& key, const std::string& value, const std::string& why) {
  throw std::invalid_argument(key + " = '" + value + "': " + why);
}
std::string num(double v) { return shortestDouble(v); }

// Each enum's names, once: parsing and printing both read these tables.
template <typename E>
using Names = std::initializer_list<std::pair<const char*, E>>;
constexpr Names<Approach> kApproaches = {{"glocal", Approach::Glocal}, {"planner", Approach::Planner},
                                         {"agents", Approach::Agents}, {"adaptive", Approach::Adaptive}};
constexpr Names<ReplanModel> kReplanModels = {{"deterministic", ReplanModel::Deterministic},
                                              {"realtime", ReplanModel::Realtime}};
constexpr Names<TimeMode> kTimeModes = {{"lockstep", TimeMode::Lockstep}, {"wall", TimeMode::Wall}};
constexpr Names<Motion> kMotions = {{"simulated", Motion::Simulated}, {"navigation", Motion::Navigation}};
constexpr Names<ReplyPolicy> kReplyPolicies = {{"all", ReplyPolicy::All}, {"first", ReplyPolicy::First},
                                               {"first_seeded", ReplyPolicy::FirstSeeded}};
constexpr Names<FailureKind> kFailureKinds = {{"full", FailureKind::Full}, {"partial", FailureKind::Partial},
                                              {"mixed", FailureKind::Mixed}};
constexpr Names<ReplanStrategy> kReplanStrategies = {
    {"paper", ReplanStrategy::Paper},         {"task_count", ReplanStrategy::TaskCount},
    {"makespan", ReplanStrategy::Makespan},   {"latency", ReplanStrategy::Latency},
    {"lookahead", ReplanStrategy::Lookahead}, {"lookahead_last", ReplanStrategy::LookaheadLast}};
constexpr Names<LookaheadSeed> kLookaheadSeeds = {{"own", LookaheadSeed::Own}, {"planner", LookaheadSeed::Planner}};
constexpr Names<WonTaskInsertion> kInsertions = {{"cheapest", WonTaskInsertion::Cheapest},
                                                 {"append", WonTaskInsertion::Append}};
constexpr Names<ReplyState> kReplyStates = {{"snapshot", ReplyState::Snapshot}, {"live", ReplyState::Live}};

template <typename E>
E parseOne(const std::string& key, const std::string& text, Names<E> names) {
  std::string list;
  for (const auto& [n, value] : names) {
    if (text == n) return value;
    list += (list.empty() ? "" : " | ") + std::string(n);
  }
  bad(key, text, "must be " + list);
}
template <typename E>
const char* nameOf(E value, Names<E> names) {
  for (const auto& [n, v] : names) {
    if (v == value) return n;
  }
  return "?";
}
}  // namespace

Approach parseApproach(const std::string& key, const std::string& text) { return parseOne(key, text, kApproaches); }
ReplanModel parseReplanModel(const std::string& key, const std::string& text) {
  return parseOne(key, text, kReplanModels);
}
TimeMode parseTimeMode(const std::string& key, const std::string& text) { return parseOne(key, text, kTimeModes); }
Motion parseMotion(const std::string& key, const std::string& text) { return parseOne(key, text, kMotions); }
ReplyPolicy parseReplyPolicy(const std::string& key, const std::string& text) {
  return parseOne(key, text, kReplyPolicies);
}
FailureKind parseFailureKind(const std::string& key, const std::string& text) {
  return parseOne(key, text, kFailureKinds);
}
ReplanStrategy parseReplanStrategy(const std::string& key, const std::string& text) {
  return parseOne(key, text, kReplanStrategies);
}
WonTaskInsertion parseWonTaskInsertion(const std::string& key, const std::string& text) {
  return parseOne(key, text, kInsertions);
}
ReplyState parseReplyState(const std::string& key, const std::string& text) {
  return parseOne(key, text, kReplyStates);
}
void parseInto(const std::string& key, const std::string& text, Approach& into) { into = parseApproach(key, text); }
void parseInto(const std::string& key, const std::string& text, ReplanModel& into) {
  into = parseReplanModel(key, text);
}
void parseInto(const std::string& key, const std::string& text, TimeMode& into) { into = parseTimeMode(key, text); }
void parseInto(const std::string& key, const std::string& text, Motion& into) { into = parseMotion(key, text); }
void parseInto(const std::string& key, const std::string& text, ReplyPolicy& into) {
  into = parseReplyPolicy(key, text);
}
void parseInto(const std::string& key, const std::string& text, FailureKind& into) {
  into = parseFailureKind(key, text);
}
void parseInto(const std::string& key, const std::string& text, ReplanStrategy& into) {
  into = parseReplanStrategy(key, text);
}
void parseInto(const std::string& key, const std::string& text, WonTaskInsertion& into) {
  into = parseWonTaskInsertion(key, text);
}
void parseInto(const std::string& key, const std::string& text, ReplyState& into) { into = parseReplyState(key, text); }
void parseInto(const std::string& key, const std::string& text, LookaheadSeed& into) {
  into = parseOne(key, text, kLookaheadSeeds);
}

const char* name(Approach a) { return nameOf(a, kApproaches); }
const char* name(ReplanModel m) { return nameOf(m, kReplanModels); }
const char* name(TimeMode m) { return nameOf(m, kTimeModes); }
const char* name(Motion m) { return nameOf(m, kMotions); }
const char* name(ReplyPolicy p) { return nameOf(p, kReplyPolicies); }
const char* name(FailureKind k) { return nameOf(k, kFailureKinds); }
const char* name(ReplanStrategy s) { return nameOf(s, kReplanStrategies); }
const char* name(WonTaskInsertion i) { return nameOf(i, kInsertions); }
const char* name(ReplyState s) { return nameOf(s, kReplyStates); }
const char* name(LookaheadSeed s) { return nameOf(s, kLookaheadSeeds); }

void validateSystem(const RunConfig& c) {
  if (!std::isfinite(c.tick_s) || c.tick_s <= 0) bad("tick_s", num(c.tick_s), "must be > 0 seconds");
  if (c.replan_ticks < 2) {
    bad("replan_ticks", std::to_string(c.replan_ticks), "must be >= 2 (the request tick and the tick the agents stop)");
  }
  if (!(c.message_loss >= 0 && c.message_loss < 1)) bad("message_loss", num(c.message_loss), "must be in [0, 1)");
  if (!(c.resend_s > 0 && std::isfinite(c.resend_s))) bad("resend_s", num(c.resend_s), "must be > 0 seconds");
  if (!(c.relink_check_s > 0 && std::isfinite(c.relink_check_s))) {
    bad("relink_check_s", num(c.relink_check_s), "must be > 0 seconds");
  }
  if (!(c.time_scale > 0 && std::isfinite(c.time_scale))) {
    bad("time_scale", num(c.time_scale), "must be > 0 (simulated seconds per wall second)");
  }
  // In wall time a re-plan costs the time it takes: there is no tick to hold for it.
  if (c.time == TimeMode::Wall && c.replan_model != ReplanModel::Realtime) {
    bad("replan_model", name(c.replan_model), "must be realtime with time: wall (nothing waits for a plan)");
  }
  // Robots do not stop while their team negotiates.
  if (c.motion == Motion::Navigation && c.time != TimeMode::Wall) {
    bad("motion", name(c.motion), "needs time: wall (robots keep driving while their team negotiates)");
  }
}

void validateAgent(const RunConfig& c, const std::vector<std::string>& agent_names) {
  if (!std::isfinite(c.reply_timeout_s) || c.reply_timeout_s <= 0) {
    bad("agent/reply_timeout_s", num(c.reply_timeout_s), "must be > 0 seconds");
  }
  if (!(c.help_resend_s > 0 && std::isfinite(c.help_resend_s))) {
    bad("agent/help_resend_s", num(c.help_resend_s), "must be > 0 seconds");
  }
  if (!(c.heartbeat_period_s > 0 && std::isfinite(c.heartbeat_period_s))) {
    bad("agent/heartbeat_period_s", num(c.heartbeat_period_s), "must be > 0 seconds");
  }
  if (c.goal_failures < 1) bad("agent/goal_failures", std::to_string(c.goal_failures), "must be >= 1");
  if (!(c.pose_timeout_s > 0 && std::isfinite(c.pose_timeout_s))) {
    bad("agent/pose_timeout_s", num(c.pose_timeout_s), "must be > 0 seconds");
  }
  if (c.replan_retries < 0) bad("agent/replan_retries", std::to_string(c.replan_retries), "must be >= 0");
  if (!(c.replan_retry_s > 0 && std::isfinite(c.replan_retry_s))) {
    bad("agent/replan_retry_s", num(c.replan_retry_s), "must be > 0 seconds");
  }
  if (!(c.replan_timeout_s > 0 && std::isfinite(c.replan_timeout_s))) {
    bad("agent/replan_timeout_s", num(c.replan_timeout_s), "must be > 0 seconds");
  }
  if (!(c.seeded_reply_delay_s > 0 && std::isfinite(c.seeded_reply_delay_s))) {
    bad("agent/seeded_reply_delay_s", num(c.seeded_reply_delay_s), "must be > 0 seconds");
  }
  if (!(c.seeded_check_s > 0 && std::isfinite(c.seeded_check_s))) {
    bad("agent/seeded_check_s", num(c.seeded_check_s), "must be > 0 seconds");
  }
  if (c.strategy_max_tasks < 0) bad("agent/strategy_max_tasks", std::to_string(c.strategy_max_tasks), "must be >= 0");
  if (!(c.strategy_max_degradation >= 0 && std::isfinite(c.strategy_max_degradation))) {
    bad("agent/strategy_max_degradation", num(c.strategy_max_degradation), "must be >= 0 (a fraction: 0.1 = 10 %)");
  }
  if (!(c.strategy_planner_factor > 0 && std::isfinite(c.strategy_planner_factor))) {
    bad("agent/strategy_planner_factor", num(c.strategy_planner_factor), "must be > 0");
  }
  if (!(c.strategy_lookahead_share > 0 && c.strategy_lookahead_share <= 1)) {
    bad("agent/strategy_lookahead_share", num(c.strategy_lookahead_share), "must be in (0, 1]");
  }
  if (c.expected_replan_ticks < 0) {
    bad("agent/expected_replan_ticks", std::to_string(c.expected_replan_ticks), "must be >= 0 ticks");
  }
  if (!(c.willingness >= -1 && c.willingness <= 1)) bad("agent/willingness", num(c.willingness), "must be in [-1, 1]");
  if (c.approach == Approach::Adaptive && c.reply_state == ReplyState::Live) {
    bad("agent/reply_state", name(c.reply_state),
        "approach adaptive predicts the round from the failure tick's world state: needs snapshot");
  }
  if (c.predictsThePlanner() && c.time == TimeMode::Wall) {
    // In wall time a negotiation may start ticks after its failure, each agent's from another
    // world state: their GA runs would differ and the survivors could disagree.
    bad("agent/replan_strategy", name(c.replan_strategy),
        "needs time: lockstep (in wall time the survivors would "
        "predict from different world states)");
  }
  const std::set<std::string> names(agent_names.begin(), agent_names.end());
  for (const auto& [agent, w] : c.willingness_by_agent) {
    const std::string key = "agent/willingness_by_agent/" + agent;
    if (!names.count(agent)) bad(key, num(w), "no agent '" + agent + "' in the mission");
    if (!(w >= -1 && w <= 1)) bad(key, num(w), "must be in [-1, 1]");
  }
}

void validateEnvironment(const RunConfig& c, std::size_t agent_count) {
  if (c.failures < 0 || static_cast<std::size_t>(c.failures) >= agent_count) {
    bad("environment/failures", std::to_string(c.failures), "must be in [0, " + std::to_string(agent_count - 1) + "]");
  }
  if (!(c.failure_window_low >= 0 && std::isfinite(c.failure_window_low))) {
    bad("environment/failure_window_low", num(c.failure_window_low), "must be >= 0");
  }
  if (!(c.failure_window_high >= c.failure_window_low && std::isfinite(c.failure_window_high))) {
    bad("environment/failure_window_high", num(c.failure_window_high), "must be >= failure_window_low");
  }
  if (c.local_repair_ticks < 0) bad("environment/local_repair_ticks", std::to_string(c.local_repair_ticks), "must be >= 0");
  if (!(c.stall_timeout_s > 0 && std::isfinite(c.stall_timeout_s))) {
    bad("environment/stall_timeout_s", num(c.stall_timeout_s), "must be > 0 seconds");
  }
  if (!(c.agent_timeout_s > 0 && std::isfinite(c.agent_timeout_s))) {
    bad("environment/agent_timeout_s", num(c.agent_timeout_s), "must be > 0 seconds");
  }
  if (c.world_keyframe_period_ticks < 1) {
    bad("environment/world_keyframe_period_ticks", std::to_string(c.world_keyframe_period_ticks), "must be >= 1 tick");
  }
  // Found before the mission starts, not when its result is due.
  if (!c.result_file.empty()) {
    const std::string why = unwritableReason(c.result_file);
    if (!why.empty()) bad("environment/result_file", c.result_file, "cannot be written: " + why);
  }
}

void validateClock(const RunConfig& c) {
  if (!(c.max_rate_hz >= 0 && std::isfinite(c.max_rate_hz))) {
    bad("clock/max_rate_hz", num(c.max_rate_hz), "must be >= 0 (0 = no limit)");
  }
  if (c.time == TimeMode::Wall && c.max_rate_hz > 0) {
    bad("clock/max_rate_hz", num(c.max_rate_hz), "must be 0 with time: wall (ticks come every tick_s / time_scale)");
  }
  std::set<std::string> seen;
  for (const auto& o : c.clock_observers) {
    if (o.empty() || o == "environment") bad("clock/observers", o, "must name a node other than the environment");
    if (!seen.insert(o).second) bad("clock/observers", o, "listed twice");
  }
}

namespace {
// Reads one file's keys into the config through the parameter tables. `required` files (the
// defaults) must have every key of their tables; an overlay may have any subset. Unknown keys
// are errors either way.
class Reader {
 public:
  Reader(std::string file, RunConfig& c) : file_(std::move(file)), c_(c) {}

  void apply(const YAML::Node& root, bool required) {
    if (!root.IsDefined() || root.IsNull()) {
      if (required) fail("(document)", "", "empty parameter file");
      return;
    }
    if (!root.IsMap()) fail("(document)", "", "must be a mapping of parameter: value");
    std::set<std::string> seen;
    for (const auto& kv : root) {
      const std::string key = keyOf("", kv.first);
      const YAML::Node v = kv.second;
      if (key == "agent" || key == "environment" || key == "clock") {
        section(key, v);
      } else if (key == "approach") {
        read(key, v, c_.approach);  // a launch arg; an overlay may set it too
      } else if (key == "planner" || key == "seed" || key == "mission_file") {
        continue;  // the GA's keys (checked by loadGaParams) and launch args
      } else if (!readFrom(key, "", v, seen, [&](auto&& f) { visitSystemParams(c_, f); })) {
        fail(key, show(v), "unknown parameter");
      }
    }
    if (required) requireAll("", seen, [&](auto&& f) { visitSystemParams(c_, f); });
  }

  void section(const std::string& ns, const YAML::Node& m, bool required = false) {
    const bool empty = !m.IsDefined() || m.IsNull();  // a file of comments only: every key missing
    if (!(required && empty) && !m.IsMap()) fail(ns, show(m), "must be a mapping");
    auto table = [&](auto&& f) {
      if (ns == "agent") visitAgentParams(c_, f);
      else if (ns == "environment") visitEnvironmentParams(c_, f);
      else visitClockParams(c_, f);
    };
    std::set<std::string> seen;
    for (const auto& kv : empty ? YAML::Node(YAML::NodeType::Map) : m) {
      const std::string key = keyOf(ns, kv.first);
      if (!readFrom(key, ns + "/", kv.second, seen, table)) fail(ns + "/" + key, show(kv.second), "unknown parameter");
    }
    if (required) requireAll(ns + "/", seen, table);
  }

 private:
  // `? [a, b]: 1` or `{x: 1}: 2` make keys that are not names (found by glocal_fuzz).
  std::string keyOf(const std::string& where, const YAML::Node& key) const {
    if (!key.IsScalar()) fail(where.empty() ? "(key)" : where, show(key), "a key must be a plain name");
    return key.Scalar();
  }

  // Reads `key` into its member if the table has it; false when it does not.
  template <typename Table>
  bool readFrom(const std::string& key, const std::string& prefix, const YAML::Node& v, std::set<std::string>& seen,
                Table table) {
    bool found = false;
    table([&](const char* k, auto& member) {
      if (found || key != k) return;
      read(prefix + key, v, member);
      found = true;
    });
    if (found) seen.insert(key);
    return found;
  }

  // The defaults files are the one source of every default: a key missing there is an error,
  // not a silent fallback to the value compiled into RunConfig.
  template <typename Table>
  void requireAll(const std::string& prefix, const std::set<std::string>& seen, Table table) const {
    table([&](const char* key, auto&) {
      if (!seen.count(key)) fail(prefix + key, "", "required parameter is missing (a defaults file must set every key)");
    });
  }

  void read(const std::string& key, const YAML::Node& v, double& into) const { into = as<double>(key, v, "a number"); }
  void read(const std::string& key, const YAML::Node& v, int& into) const { into = as<int>(key, v, "an integer"); }
  void read(const std::string& key, const YAML::Node& v, std::string& into) const {
    into = v.IsNull() ? "" : as<std::string>(key, v, "a string");
  }
  void read(const std::string& key, const YAML::Node& v, std::vector<std::string>& into) const {
    if (!v.IsSequence()) fail(key, show(v), "must be a list of node names");
    into.clear();
    for (const auto& item : v) into.push_back(as<std::string>(key, item, "a string"));
  }
  void read(const std::string& key, const YAML::Node& v, std::map<std::string, double>& into) const {
    if (!v.IsMap()) fail(key, show(v), "must be a mapping agent: willingness");
    for (const auto& w : v) {
      const std::string agent = keyOf(key, w.first);
      into[agent] = as<double>(key + "/" + agent, w.second, "a number");
    }
  }
  template <typename E, typename = std::enable_if_t<std::is_enum_v<E>>>
  void read(const std::string& key, const YAML::Node& v, E& into) const {
    const std::string text = as<std::string>(key, v, "a string");
    try {
      parseInto(key, text, into);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(file_ + ": " + e.what());
    }
  }

  static std::string show(const YAML::Node& v) { return v.IsScalar() ? v.Scalar() : ""; }
  [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& why) const {
    throw std::invalid_argument(file_ + ": " + key + " = '" + value + "': " + why);
  }
  template <typename T>
  T as(const std::string& key, const YAML::Node& v, const char* what) const {
    if (!v.IsScalar()) fail(key, show(v), std::string("must be ") + what);
    try {
      return v.as<T>();
    } catch (const YAML::Exception&) {
      fail(key, show(v), std::string("must be ") + what);
    }
  }

  std::string file_;
  RunConfig& c_;
};

YAML::Node loadYaml(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument(path + ": cannot open parameter file");
  } catch (const YAML::ParserException& e) {
    throw std::invalid_argument(path + ": malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}
}  // namespace

RunConfig loadRunConfig(const std::string& config_dir, const std::string& overlay) {
  RunConfig c;
  const std::string system = config_dir + "/system.yaml";
  Reader(system, c).apply(loadYaml(system), true);
  for (const char* ns : {"agent", "environment", "clock"}) {
    const std::string path = config_dir + "/" + ns + ".yaml";
    Reader reader(path, c);
    reader.section(ns, loadYaml(path), /*required=*/true);
  }
  if (!overlay.empty()) Reader(overlay, c).apply(loadYaml(overlay), false);
  return c;
}

}  // namespace glocal
