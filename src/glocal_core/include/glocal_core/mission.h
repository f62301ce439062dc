#pragma once
// The mission model of docs/design.md §4–6 (README "Mission"): agents with capability sets, tasks needing exactly one
// capability. Plain data plus name look-ups; validation lives in mission_validation.h.
#include <cstdint>
#include <string>
#include <vector>

namespace glocal {

struct Vec2 {
  double x = 0.0;  // [m]
  double y = 0.0;  // [m]
};

double distance(const Vec2& a, const Vec2& b);

// Bit c set = the agent has mission.capabilities[c]. 64 capabilities are far more than any
// mission of the paper needs and keep the capability test a single AND.
using CapabilityMask = std::uint64_t;
constexpr std::size_t kMaxCapabilities = 64;

struct Agent {
  std::string name;
  Vec2 position;                // start position [m]
  CapabilityMask capabilities = 0;
};

struct Task {
  std::string name;
  Vec2 position;                // [m]
  int capability = -1;          // index into Mission::capabilities
  double duration_s = 0.0;      // on-site work [s]
};

struct Mission {
  std::string name;
  double v_max = 10.0;          // [m/s], all agents
  bool return_to_start = false;
  std::vector<std::string> capabilities;
  std::vector<Agent> agents;
  std::vector<Task> tasks;

  int capabilityIndex(const std::string& capability) const;  // -1 when unknown
  int agentIndex(const std::string& agent) const;            // -1 when unknown
  int taskIndex(const std::string& task) const;              // -1 when unknown
  std::vector<std::string> capabilityNames(CapabilityMask mask) const;
  std::vector<std::string> agentNames() const;  // in mission order
};

inline bool canDo(CapabilityMask agent_capabilities, int task_capability) {
  return (agent_capabilities >> task_capability) & 1U;
}

}  // namespace glocal
