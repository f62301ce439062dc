#pragma once
// Precomputed travel times between every pair of nodes of a PlanningProblem, so route evaluation
// in the GA's inner loop is table look-ups and additions only.
#include <vector>

#include "glocal_core/planning_problem.h"

namespace glocal {

class TravelTable {
 public:
  explicit TravelTable(const PlanningProblem& problem);

  // Node ids: task t -> t; agent a's start -> startNode(a); agent a's home -> homeNode(a).
  int startNode(int agent) const { return task_count_ + agent; }
  int homeNode(int agent) const { return task_count_ + agent_count_ + agent; }
  // Travel time between two nodes at v_max [s].
  double time(int from, int to) const { return times_[static_cast<std::size_t>(from) * nodes_ + to]; }
  // Agent a's travel time between two nodes at its own speed [s] (exactly time() at v_max).
  double time(int agent, int from, int to) const { return time(from, to) * slowness_[agent]; }
  // Agent a's drive at the end of its route when its last stop is `node` [s]: to the nearest
  // depot when the problem has depots, else home for closed tours, else nothing.
  double endTime(int agent, int node) const {
    if (has_depots_) return depot_times_[node] * slowness_[agent];
    return return_to_start_ ? time(node, homeNode(agent)) * slowness_[agent] : 0.0;
  }
  bool uniformSpeed() const { return uniform_speed_; }
  // v_max / agent a's speed: time(a, from, to) == time(from, to) * slowness(a).
  double slowness(int agent) const { return slowness_[agent]; }

 private:
  void fillFromMap(const GridTravel& map, const std::vector<Vec2>& where, const PlanningProblem& problem);
  int task_count_;
  int agent_count_;
  std::size_t nodes_;
  std::vector<double> times_;
  std::vector<double> depot_times_;  // per node: to the nearest depot at v_max [s]
  std::vector<double> slowness_;     // per agent: v_max / its speed (1 at v_max)
  bool has_depots_ = false, return_to_start_ = false, uniform_speed_ = true;
};

}  // namespace glocal
