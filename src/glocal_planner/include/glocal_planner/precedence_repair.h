#pragma once
// Paper mode with precedence (docs/design.md §14): the paper's four mutations know nothing of
// precedence, so each child is repaired right after its mutation, before it is evaluated, and the
// repaired genes are what the child inherits (Lamarckian repair). The encoding and the operators
// stay the paper's; every individual the GA evaluates keeps every pair and every pin.
//
// The rule, per broken group (tasks linked by precedence, docs/design.md §14):
// 1. Agent: the group's pin; else the agent holding the group's last task (so moving that task
//    moves the group) when it can do the whole group; else the agent of another member that can;
//    else the lowest-numbered agent that can (validation guarantees one).
// 2. Members on other agents move to that agent, just before the first member already there.
// 3. The slots the group's members hold on that agent are refilled in an order that keeps every
//    pair, each slot taking the ready member that stood earliest (a stable topological order).
// Genes that keep every pair and pin are left exactly as they are.
#include <vector>

#include "glocal_core/planning_problem.h"
#include "glocal_core/precedence.h"
#include "glocal_planner/chromosome.h"

namespace glocal_planner {

class PrecedenceRepair {
 public:
  explicit PrecedenceRepair(const glocal::PlanningProblem& problem);
  // Whether the problem has any pair or pin (otherwise repair() never changes anything).
  bool active() const { return !linked_.empty(); }
  // Repairs `genes` in place by the rule above; returns whether anything changed (then `starts`
  // is recomputed).
  bool repair(Genes& genes, Starts& starts);

 private:
  bool broken(int group) const;
  int targetAgent(int group, const std::vector<glocal::Route>& routes) const;
  void reorder(int group, glocal::Route& route) const;

  const glocal::PlanningProblem& problem_;
  glocal::PrecedenceGroups groups_;
  std::vector<int> linked_;  // groups with two or more tasks, or a pin
  GeneCodec codec_;
  // Scratch: per task its agent and gene position in the genes being repaired.
  std::vector<int> owner_, position_;
};

}  // namespace glocal_planner
