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

 private:
  int task_count_;
  int agent_count_;
  std::size_t nodes_;
  std::vector<double> times_;
};

}  // namespace glocal
