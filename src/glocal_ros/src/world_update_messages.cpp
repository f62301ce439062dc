#include "glocal_ros/world_update_messages.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

namespace glocal_ros {

namespace {

// Two entries that differ at most in motion and on-site work (the tick aside: every entry of a
// world state carries the world's).
bool sameButProgress(const glocal_msgs::AgentState& a, const glocal_msgs::AgentState& b) {
  return a.agent == b.agent && a.state == b.state && a.current_task == b.current_task &&
         a.allocated_tasks == b.allocated_tasks && a.completed_now == b.completed_now &&
         a.lost_capabilities == b.lost_capabilities;
}

// Bit for bit (-0.0 is not 0.0): the rebuilt world must be the whole state's, byte for byte.
bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool sameProgress(const glocal_msgs::AgentState& a, const glocal_msgs::AgentState& b) {
  return sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.work_done_s, b.work_done_s);
}

// The names of `after` not in `before`, both in the mission's order; nothing when a name of
// `before` is missing from `after` (completions and failures are only ever added: a delta cannot
// say otherwise, so the update is then a keyframe).
std::optional<std::vector<std::string>> added(const std::vector<std::string>& before,
                                              const std::vector<std::string>& after) {
  std::vector<std::string> out;
  std::size_t i = 0;
  for (const auto& name : after) {
    if (i < before.size() && before[i] == name) {
      ++i;
    } else {
      out.push_back(name);
    }
  }
  if (i != before.size()) return std::nullopt;
  return out;
}

glocal_msgs::WorldUpdate keyframeOf(const glocal_msgs::WorldState& after) {
  glocal_msgs::WorldUpdate u;
  u.tick = after.tick;
  u.base_tick = after.tick;
  u.keyframe = true;
  u.changed = after.agents;
  u.completed_tasks = after.completed_tasks;
  u.broken_agents = after.broken_agents;
  u.replan_pending = after.replan_pending;
  u.replan_requested_tick = after.replan_requested_tick;
  return u;
}

// `list` (in the mission's order by `index`) with `more` merged in.
template <class IndexOf>
void mergeInOrder(std::vector<std::string>& list, const std::vector<std::string>& more, IndexOf index,
                  const char* what) {
  for (const auto& name : more) {
    const int k = index(name);
    if (k < 0) throw std::invalid_argument(std::string("world update: unknown ") + what + " '" + name + "'");
    auto at = std::lower_bound(list.begin(), list.end(), k, [&](const std::string& n, int v) { return index(n) < v; });
    if (at != list.end() && *at == name) continue;
    list.insert(at, name);
  }
}

}  // namespace

glocal_msgs::WorldUpdate worldUpdate(const glocal_msgs::WorldState* before, const glocal_msgs::WorldState& after) {
  if (!before || before->agents.size() != after.agents.size()) return keyframeOf(after);
  auto completed = added(before->completed_tasks, after.completed_tasks);
  auto broken = added(before->broken_agents, after.broken_agents);
  if (!completed || !broken) return keyframeOf(after);
  glocal_msgs::WorldUpdate u;
  u.tick = after.tick;
  u.base_tick = before->tick;
  u.replan_pending = after.replan_pending;
  u.replan_requested_tick = after.replan_requested_tick;
  u.completed_tasks = std::move(*completed);
  u.broken_agents = std::move(*broken);
  for (std::size_t a = 0; a < after.agents.size(); ++a) {
    const glocal_msgs::AgentState& was = before->agents[a];
    const glocal_msgs::AgentState& now = after.agents[a];
    if (!sameButProgress(was, now)) {
      u.changed.push_back(now);
    } else if (!sameProgress(was, now)) {
      u.progressed.push_back(static_cast<std::uint32_t>(a));
      u.progressed_x.push_back(now.x);
      u.progressed_y.push_back(now.y);
      u.progressed_work_done_s.push_back(now.work_done_s);
    }
  }
  return u;
}

void checkProgressed(const glocal_msgs::WorldUpdate& u, std::size_t agents) {
  if (u.progressed_x.size() != u.progressed.size() || u.progressed_y.size() != u.progressed.size() ||
      u.progressed_work_done_s.size() != u.progressed.size()) {
    throw std::invalid_argument("world update: progressed lists of different lengths");
  }
  for (std::uint32_t a : u.progressed) {
    if (a >= agents) throw std::invalid_argument("world update: agent index " + std::to_string(a));
  }
}

void applyWorldUpdate(const glocal::Mission& mission, glocal_msgs::WorldState& held,
                      const glocal_msgs::WorldUpdate& u) {
  const std::size_t n = mission.agents.size();
  checkProgressed(u, n);
  if (u.keyframe) {
    held = glocal_msgs::WorldState();
    held.agents.resize(n);
    for (std::size_t a = 0; a < n; ++a) held.agents[a].agent = mission.agents[a].name;
  } else if (held.agents.size() != n) {
    throw std::invalid_argument("world update: a delta on a world of " + std::to_string(held.agents.size()) +
                                " agents, the mission has " + std::to_string(n));
  }
  held.tick = u.tick;
  for (std::size_t i = 0; i < u.progressed.size(); ++i) {
    glocal_msgs::AgentState& s = held.agents[u.progressed[i]];
    s.x = u.progressed_x[i];
    s.y = u.progressed_y[i];
    s.work_done_s = u.progressed_work_done_s[i];
  }
  for (const auto& entry : u.changed) {
    const int a = mission.agentIndex(entry.agent);
    if (a < 0) throw std::invalid_argument("world update: unknown agent '" + entry.agent + "'");
    held.agents[a] = entry;
  }
  for (auto& s : held.agents) s.tick = u.tick;
  mergeInOrder(
      held.completed_tasks, u.completed_tasks, [&](const std::string& t) { return mission.taskIndex(t); }, "task");
  mergeInOrder(
      held.broken_agents, u.broken_agents, [&](const std::string& a) { return mission.agentIndex(a); }, "agent");
  held.replan_pending = u.replan_pending;
  held.replan_requested_tick = u.replan_requested_tick;
}

}  // namespace glocal_ros
