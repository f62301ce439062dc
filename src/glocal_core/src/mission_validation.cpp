#include "glocal_core/mission_validation.h"

#include <cmath>
#include <set>
#include <sstream>

#include "glocal_core/mission_error.h"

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
}  // namespace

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
}

}  // namespace glocal
