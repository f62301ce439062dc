#include "glocal_core/mission_validation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>

#include "glocal_core/mission_error.h"
#include "glocal_core/mission_map.h"

namespace glocal {

namespace {
std::string num(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string indexed(const char* list, std::size_t i, const char* field) {
  return std::string(list) + "[" + std::to_string(i) + "]." + field;
}

void checkPosition(const Vec2& p, const std::string& source, const std::string& field) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    throw MissionError(source, field, "[" + num(p.x) + ", " + num(p.y) + "]",
                       "coordinates must be finite numbers");
  }
}
// Precedence: every successor a known other task, once; no cycle; and each group of tasks linked
// by precedence (they must all go to one agent) doable by some single agent.
void validatePrecedence(const Mission& m, const std::string& source) {
  const std::size_t n = m.tasks.size();
  for (std::size_t i = 0; i < n; ++i) {
    std::set<int> seen;
    for (std::size_t k = 0; k < m.tasks[i].before.size(); ++k) {
      const int s = m.tasks[i].before[k];
      const std::string field = indexed("tasks", i, "before") + "[" + std::to_string(k) + "]";
      if (s < 0 || static_cast<std::size_t>(s) >= n) throw MissionError(source, field, std::to_string(s), "unknown task");
      if (static_cast<std::size_t>(s) == i) throw MissionError(source, field, m.tasks[i].name, "a task cannot come before itself");
      if (!seen.insert(s).second) throw MissionError(source, field, m.tasks[s].name, "named twice");
    }
  }
  // Cycle: depth-first search, 0 = unvisited, 1 = on the path, 2 = done.
  std::vector<int> state(n, 0);
  std::vector<int> path;
  std::function<void(int)> visit = [&](int t) {
    state[t] = 1;
    path.push_back(t);
    for (int s : m.tasks[t].before) {
      if (state[s] == 1) {
        std::string cycle;
        for (auto it = std::find(path.begin(), path.end(), s); it != path.end(); ++it) cycle += m.tasks[*it].name + " -> ";
        throw MissionError(source, indexed("tasks", static_cast<std::size_t>(t), "before"), m.tasks[s].name,
                           "precedence cycle " + cycle + m.tasks[s].name);
      }
      if (state[s] == 0) visit(s);
    }
    path.pop_back();
    state[t] = 2;
  };
  for (std::size_t t = 0; t < n; ++t) {
    if (state[t] == 0) visit(static_cast<int>(t));
  }
  // Groups: connected components of the precedence pairs, each to be done by one agent.
  const std::vector<int> group = precedenceGroups(m);
  std::vector<CapabilityMask> needs(n, 0);
  std::vector<int> size(n, 0);
  for (std::size_t t = 0; t < n; ++t) {
    needs[group[t]] |= CapabilityMask{1} << m.tasks[t].capability;
    ++size[group[t]];
  }
  for (std::size_t t = 0; t < n; ++t) {
    if (group[t] != static_cast<int>(t) || size[t] < 2) continue;  // once per linked group, at its first task
    bool someone = false;
    for (const Agent& a : m.agents) someone = someone || (a.capabilities & needs[t]) == needs[t];
    if (someone) continue;
    std::string names;
    for (std::size_t u = 0; u < n; ++u) {
      if (group[u] == static_cast<int>(t)) names += (names.empty() ? "" : ", ") + m.tasks[u].name;
    }
    std::string caps;
    for (const auto& c : m.capabilityNames(needs[t])) caps += (caps.empty() ? "" : ", ") + c;
    throw MissionError(source, indexed("tasks", t, "before"), names,
                       "these tasks are linked by precedence, so one agent must do them all, but no agent has every "
                       "capability they need (" + caps + ")");
  }
}

void validateExtensions(const Mission& m, const std::string& source) {
  const Objective& o = m.objective;
  if (!std::isfinite(o.makespan) || o.makespan < 0.0) {
    throw MissionError(source, "mission.objective.makespan", num(o.makespan), "must be a finite weight >= 0");
  }
  if (!std::isfinite(o.sum) || o.sum < 0.0) throw MissionError(source, "mission.objective.sum", num(o.sum), "must be a finite weight >= 0");
  if (o.makespan == 0.0 && o.sum == 0.0) {
    throw MissionError(source, "mission.objective", "{makespan: 0, sum: 0}", "at least one weight must be > 0");
  }
  for (std::size_t i = 0; i < m.agents.size(); ++i) {
    const double v = m.agents[i].speed;
    if (!std::isfinite(v) || v < 0.0) throw MissionError(source, indexed("agents", i, "speed"), num(v), "must be a finite speed > 0 m/s");
  }
  for (std::size_t d = 0; d < m.depots.size(); ++d) checkPosition(m.depots[d], source, "depots[" + std::to_string(d) + "]");
  validatePrecedence(m, source);
}
}  // namespace

std::vector<int> precedenceGroups(const Mission& m) {
  // Union-find over the precedence pairs; each group is named by its smallest task index.
  std::vector<int> parent(m.tasks.size());
  for (std::size_t t = 0; t < parent.size(); ++t) parent[t] = static_cast<int>(t);
  std::function<int(int)> root = [&](int t) { return parent[t] == t ? t : parent[t] = root(parent[t]); };
  for (std::size_t t = 0; t < m.tasks.size(); ++t) {
    for (int s : m.tasks[t].before) {
      if (s < 0 || static_cast<std::size_t>(s) >= parent.size()) continue;
      const int a = root(static_cast<int>(t)), b = root(s);
      parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<int> group(parent.size());
  for (std::size_t t = 0; t < parent.size(); ++t) group[t] = root(static_cast<int>(t));
  return group;
}

bool isValidRosName(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

void validateMission(const Mission& m, const std::string& source) {
  if (m.name.empty()) throw MissionError(source, "mission.name", "", "must not be empty");
  if (!std::isfinite(m.v_max) || m.v_max <= 0.0) {
    throw MissionError(source, "mission.v_max", num(m.v_max), "must be a finite speed > 0 m/s");
  }
  if (m.capabilities.empty()) throw MissionError(source, "capabilities", "[]", "at least one capability is needed");
  if (m.capabilities.size() > kMaxCapabilities) {
    throw MissionError(source, "capabilities", std::to_string(m.capabilities.size()),
                       "at most " + std::to_string(kMaxCapabilities) + " capabilities are supported");
  }
  std::set<std::string> seen;
  for (std::size_t c = 0; c < m.capabilities.size(); ++c) {
    const std::string field = "capabilities[" + std::to_string(c) + "]";
    if (m.capabilities[c].empty()) throw MissionError(source, field, "", "must not be empty");
    if (!seen.insert(m.capabilities[c]).second) {
      throw MissionError(source, field, m.capabilities[c], "duplicate capability");
    }
  }
  if (m.agents.empty()) throw MissionError(source, "agents", "[]", "at least one agent is needed");
  if (m.tasks.empty()) throw MissionError(source, "tasks", "[]", "at least one task is needed");

  seen.clear();
  CapabilityMask any_agent = 0;
  for (std::size_t i = 0; i < m.agents.size(); ++i) {
    const Agent& a = m.agents[i];
    if (!isValidRosName(a.name)) {
      throw MissionError(source, indexed("agents", i, "name"), a.name,
                         "must be a valid ROS name ([A-Za-z][A-Za-z0-9_]*)");
    }
    if (!seen.insert(a.name).second) {
      throw MissionError(source, indexed("agents", i, "name"), a.name, "duplicate agent name");
    }
    checkPosition(a.position, source, indexed("agents", i, "position"));
    any_agent |= a.capabilities;
  }
  seen.clear();
  for (std::size_t i = 0; i < m.tasks.size(); ++i) {
    const Task& t = m.tasks[i];
    if (t.name.empty()) throw MissionError(source, indexed("tasks", i, "name"), "", "must not be empty");
    if (!seen.insert(t.name).second) {
      throw MissionError(source, indexed("tasks", i, "name"), t.name, "duplicate task name");
    }
    checkPosition(t.position, source, indexed("tasks", i, "position"));
    if (t.capability < 0 || static_cast<std::size_t>(t.capability) >= m.capabilities.size()) {
      throw MissionError(source, indexed("tasks", i, "capability"), std::to_string(t.capability),
                         "unknown capability");
    }
    if (!std::isfinite(t.duration_s) || t.duration_s < 0.0) {
      throw MissionError(source, indexed("tasks", i, "duration"), num(t.duration_s),
                         "must be a finite number of seconds >= 0");
    }
    if (!canDo(any_agent, t.capability)) {
      throw MissionError(source, indexed("tasks", i, "capability"), m.capabilities[t.capability],
                         "no agent has this capability, so task '" + t.name + "' cannot be done");
    }
  }
  validateExtensions(m, source);
  validateOnMap(m, source);
}

}  // namespace glocal
