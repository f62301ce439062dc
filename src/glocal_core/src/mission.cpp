#include "glocal_core/mission.h"

#include <cmath>

namespace glocal {

double distance(const Vec2& a, const Vec2& b) { return std::hypot(a.x - b.x, a.y - b.y); }


int Mission::capabilityIndex(const std::string& capability) const {
  for (std::size_t i = 0; i < capabilities.size(); ++i) {
    if (capabilities[i] == capability) return static_cast<int>(i);
  }
  return -1;
}

int Mission::agentIndex(const std::string& agent) const { return agent_index_.find(agents, agent); }
std::vector<std::string> Mission::agentNames() const {
  std::vector<std::string> names;
  for (const auto& a : agents) names.push_back(a.name);
  return names;
}
std::string Mission::agentList(const std::vector<int>& indices, const std::string& separator) const {
  std::string list;
  for (int a : indices) list += (list.empty() ? "" : separator) + agents[a].name;
  return list;
}
int Mission::taskIndex(const std::string& task) const { return task_index_.find(tasks, task); }

std::vector<std::string> Mission::capabilityNames(CapabilityMask mask) const {
  std::vector<std::string> names;
  for (std::size_t c = 0; c < capabilities.size(); ++c) {
    if (canDo(mask, static_cast<int>(c))) names.push_back(capabilities[c]);
  }
  return names;
}

}  // namespace glocal
