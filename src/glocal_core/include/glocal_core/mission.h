#pragma once
// The mission model of docs/design.md §4–6 (docs/file-formats.md, "Mission": agents with capability sets, tasks needing exactly one
// capability. Plain data plus name look-ups; validation lives in mission_validation.h.
// The full ECTSP's extensions (docs/design.md §14) are optional and off by default: per-task
// precedence, per-agent speed, destination depots and the objective's weights.
#include <cstdint>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace glocal {

struct Vec2 {
  double x = 0.0;  // [m]
  double y = 0.0;  // [m]
};

double distance(const Vec2& a, const Vec2& b);  // the straight line; travel.h for the way a robot drives

class GridTravel;  // grid_travel.h

// Bit c set = the agent has mission.capabilities[c]. 64 capabilities are far more than any
// mission of the paper needs and keep the capability test a single AND.
using CapabilityMask = std::uint64_t;
constexpr std::size_t kMaxCapabilities = 64;

struct Agent {
  std::string name;
  Vec2 position;                // start position [m]
  CapabilityMask capabilities = 0;
  double speed = 0.0;           // [m/s]; 0: the mission's v_max (Mission::speedOf)
};

struct Task {
  std::string name;
  Vec2 position;                // [m]
  int capability = -1;          // index into Mission::capabilities
  double duration_s = 0.0;      // on-site work [s]
  // Precedence: tasks (indices into Mission::tasks) this one must come before, on the same agent
  // (the YAML's `before: [names]`; ECTSP's Precede column).
  std::vector<int> before{};
};

// What a plan minimises: makespan * `makespan` + (sum of the agents' route times) * `sum`.
// Default: the makespan (the paper); the ECTSP benchmark weighs 1 and 0.1.
struct Objective {
  double makespan = 1.0;
  double sum = 0.0;
  bool isDefault() const { return makespan == 1.0 && sum == 0.0; }
};

// Name -> index cache of a vector of named items, for look-ups that run for every name of every
// world state (1000 tasks x 100 agents per tick at scale; a linear scan there took 60 % of the
// agents' CPU). Mission stays plain data: a hit is checked against the item it points to, and a
// stale hit, or a miss on a vector that moved, resized or was renamed in place, rebuilds the
// cache, so editing the vectors directly is always safe. Copies start empty; thread-safe for
// concurrent look-ups. A hit needs only a shared lock: the agents of one nodelet manager share
// one Mission, and an exclusive lock per look-up had their threads queue on it (at 200 agents x
// 2000 tasks with a keyframe every tick, 74 % of the manager's CPU was under Mission::taskIndex,
// two thirds of it futex waits and wakes behind this mutex; docs/scale.md).
class NameIndex {
 public:
  NameIndex() = default;
  NameIndex(const NameIndex&) {}
  NameIndex& operator=(const NameIndex&) {  // the vectors are replaced: start empty
    std::unique_lock<std::shared_mutex> lock(mutex_);
    index_.clear();
    built_for_ = nullptr;
    built_size_ = 0;
    return *this;
  }
  template <typename Items>
  int find(const Items& items, const std::string& name) const {
    auto hit = [&](int i) { return i >= 0 && static_cast<std::size_t>(i) < items.size() && items[i].name == name; };
    {
      std::shared_lock<std::shared_mutex> lock(mutex_);
      const auto it = index_.find(name);
      if (it != index_.end() && hit(it->second)) return it->second;
    }
    // A miss or a stale hit: again under the exclusive lock (another thread may have rebuilt).
    std::unique_lock<std::shared_mutex> lock(mutex_);
    const auto it = index_.find(name);
    if (it != index_.end() && hit(it->second)) return it->second;
    if (it != index_.end() || built_for_ != items.data() || built_size_ != items.size()) {
      rebuild(items);  // stale: the vector moved, grew, shrank or was edited
      const auto again = index_.find(name);
      return again != index_.end() && hit(again->second) ? again->second : -1;
    }
    // Absent from an index of this very vector: unknown, unless an item was renamed in place.
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (items[i].name == name) {
        rebuild(items);  // renamed in place: the index is stale
        return static_cast<int>(i);
      }
    }
    return -1;
  }

 private:
  mutable std::shared_mutex mutex_;
  template <typename Items>
  void rebuild(const Items& items) const {
    index_.clear();
    for (std::size_t i = 0; i < items.size(); ++i) index_.emplace(items[i].name, static_cast<int>(i));  // first duplicate wins
    built_for_ = items.data();
    built_size_ = items.size();
  }
  mutable std::unordered_map<std::string, int> index_;
  mutable const void* built_for_ = nullptr;
  mutable std::size_t built_size_ = 0;
};

struct Mission {
  std::string name;
  double v_max = 10.0;          // [m/s], all agents
  bool return_to_start = false;
  std::vector<std::string> capabilities;
  std::vector<Agent> agents;
  std::vector<Task> tasks;
  // Destination depots [m]: with any, every route ends at the depot nearest its last stop (the
  // agent's start for an empty route), and return_to_start does not apply.
  std::vector<Vec2> depots;
  Objective objective;
  // The grid map robots drive on (the file's `map:`), shared by copies; null: open plane, straight
  // lines. With a map every point above stands at its cell's centre (mission_io snaps them).
  std::shared_ptr<const GridTravel> map{};

  const GridTravel* travel() const { return map.get(); }
  double speedOf(int agent) const { return agents[agent].speed > 0.0 ? agents[agent].speed : v_max; }
  int capabilityIndex(const std::string& capability) const;  // -1 when unknown
  int agentIndex(const std::string& agent) const;            // -1 when unknown
  int taskIndex(const std::string& task) const;              // -1 when unknown
  std::vector<std::string> capabilityNames(CapabilityMask mask) const;
  std::vector<std::string> agentNames() const;  // in mission order
  // The names of these agents (indices) joined by `separator`, for log lines.
  std::string agentList(const std::vector<int>& indices, const std::string& separator = ", ") const;

 private:
  NameIndex agent_index_, task_index_;
};

inline bool canDo(CapabilityMask agent_capabilities, int task_capability) {
  return (agent_capabilities >> task_capability) & 1U;
}

}  // namespace glocal
