#include "glocal_core/run_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "glocal_core/number_format.h"

namespace glocal {

namespace {
[[noreturn]] void bad(const std::string& key, const std::string& value, const std::string& why) {
  throw std::invalid_argument(key + " = '" + value + "': " + why);
}
std::string num(double v) { return shortestDouble(v); }

void oneOf(const std::string& key, const std::string& value, const std::set<std::string>& allowed) {
  if (allowed.count(value)) return;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : " | ") + a;
  bad(key, value, "must be " + list);
}
}  // namespace

void validateSystem(const RunConfig& c) {
  oneOf("approach", c.approach, {"glocal", "planner"});
  if (!std::isfinite(c.tick_s) || c.tick_s <= 0) bad("tick_s", num(c.tick_s), "must be > 0 seconds");
  oneOf("replan_model", c.replan_model, {"deterministic", "realtime"});
  if (c.replan_ticks < 2) {
    bad("replan_ticks", std::to_string(c.replan_ticks), "must be >= 2 (the request tick and the tick the agents stop)");
  }
}

void validateAgent(const RunConfig& c, const std::vector<std::string>& agent_names) {
  oneOf("agent/reply_policy", c.reply_policy, {"all", "first"});
  if (!std::isfinite(c.reply_timeout_s) || c.reply_timeout_s <= 0) {
    bad("agent/reply_timeout_s", num(c.reply_timeout_s), "must be > 0 seconds");
  }
  if (!(c.willingness >= -1 && c.willingness <= 1)) bad("agent/willingness", num(c.willingness), "must be in [-1, 1]");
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
}

void validateClock(const RunConfig& c) {
  if (!(c.max_rate_hz >= 0 && std::isfinite(c.max_rate_hz))) {
    bad("clock/max_rate_hz", num(c.max_rate_hz), "must be >= 0 (0 = no limit)");
  }
  std::set<std::string> seen;
  for (const auto& o : c.clock_observers) {
    if (o.empty() || o == "environment") bad("clock/observers", o, "must name a node other than the environment");
    if (!seen.insert(o).second) bad("clock/observers", o, "listed twice");
  }
}

namespace {
// Reads one file's keys into the config. `required` files must have every key (the defaults);
// an overlay may have any subset. Unknown keys are errors either way.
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
      const std::string key = kv.first.as<std::string>();
      seen.insert(key);
      const YAML::Node v = kv.second;
      if (key == "tick_s") c_.tick_s = real(key, v);
      else if (key == "replan_model") c_.replan_model = text(key, v);
      else if (key == "replan_ticks") c_.replan_ticks = integer(key, v);
      else if (key == "approach") c_.approach = text(key, v);
      else if (key == "agent") section("agent", v);
      else if (key == "environment") section("environment", v);
      else if (key == "clock") section("clock", v);
      else if (key == "planner") continue;  // the GA's keys: checked by loadGaParams
      else if (key == "seed" || key == "mission_file") continue;  // launch args
      else fail(key, show(v), "unknown parameter");
    }
    if (required) requireAll("", {"tick_s", "replan_model", "replan_ticks"}, seen);
  }

  // `required`: a defaults file, which must hold every key of its namespace.
  void section(const std::string& ns, const YAML::Node& m, bool required = false) {
    const bool empty = !m.IsDefined() || m.IsNull();  // a file of comments only: every key missing
    if (!(required && empty) && !m.IsMap()) fail(ns, show(m), "must be a mapping");
    std::set<std::string> seen;
    for (const auto& kv : empty ? YAML::Node(YAML::NodeType::Map) : m) {
      const std::string key = kv.first.as<std::string>();
      seen.insert(key);
      const std::string full = ns + "/" + key;
      const YAML::Node v = kv.second;
      if (ns == "agent" && key == "reply_policy") c_.reply_policy = text(full, v);
      else if (ns == "agent" && key == "reply_timeout_s") c_.reply_timeout_s = real(full, v);
      else if (ns == "agent" && key == "willingness") c_.willingness = real(full, v);
      else if (ns == "agent" && key == "willingness_by_agent") {
        if (!v.IsMap()) fail(full, show(v), "must be a mapping agent: willingness");
        for (const auto& w : v) c_.willingness_by_agent[w.first.as<std::string>()] = real(full + "/" + w.first.as<std::string>(), w.second);
      } else if (ns == "environment" && key == "failures") c_.failures = integer(full, v);
      else if (ns == "environment" && key == "failure_window_low") c_.failure_window_low = real(full, v);
      else if (ns == "environment" && key == "failure_window_high") c_.failure_window_high = real(full, v);
      else if (ns == "environment" && key == "local_repair_ticks") c_.local_repair_ticks = integer(full, v);
      else if (ns == "environment" && key == "result_file") c_.result_file = v.IsNull() ? "" : text(full, v);
      else if (ns == "environment" && key == "stall_timeout_s") c_.stall_timeout_s = real(full, v);
      else if (ns == "clock" && key == "max_rate_hz") c_.max_rate_hz = real(full, v);
      else if (ns == "clock" && key == "observers") {
        if (!v.IsSequence()) fail(full, show(v), "must be a list of node names");
        c_.clock_observers.clear();
        for (const auto& o : v) c_.clock_observers.push_back(text(full, o));
      }
      else fail(full, show(v), "unknown parameter");
    }
    if (!required) return;
    if (ns == "agent") requireAll("agent/", {"reply_policy", "reply_timeout_s", "willingness", "willingness_by_agent"}, seen);
    if (ns == "environment") {
      requireAll("environment/", {"failures", "failure_window_low", "failure_window_high", "local_repair_ticks",
                                  "result_file", "stall_timeout_s"}, seen);
    }
    if (ns == "clock") requireAll("clock/", {"max_rate_hz", "observers"}, seen);
  }

 private:
  // The defaults files are the one source of every default: a key missing there is an error,
  // not a silent fallback to the value compiled into RunConfig.
  void requireAll(const std::string& prefix, const std::vector<std::string>& keys, const std::set<std::string>& seen) const {
    for (const auto& key : keys) {
      if (!seen.count(key)) fail(prefix + key, "", "required parameter is missing (a defaults file must set every key)");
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
  double real(const std::string& key, const YAML::Node& v) const { return as<double>(key, v, "a number"); }
  int integer(const std::string& key, const YAML::Node& v) const { return as<int>(key, v, "an integer"); }
  std::string text(const std::string& key, const YAML::Node& v) const { return as<std::string>(key, v, "a string"); }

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
