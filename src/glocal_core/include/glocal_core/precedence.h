#pragma once
// Precedence on a PlanningProblem (docs/design.md §14): tasks linked by `before` pairs form a group
// that one agent does, in an order that keeps every pair. The planner's two modes and the
// re-planning problem share this one reading of the pairs.
#include <string>
#include <vector>

#include "glocal_core/planning_problem.h"
#include "glocal_core/routes.h"

namespace glocal {

struct PrecedenceGroups {
  // Per planning task: its group. Every task is in exactly one group; most are alone in theirs.
  std::vector<int> group_of;
  // Per group: its tasks in one order that keeps every pair (a topological order, ties by index).
  std::vector<std::vector<int>> members;
  // Per group: the capabilities its tasks need (one agent needs them all).
  std::vector<CapabilityMask> needs;
  // Per group: the planning agent bound to it (a member's pinned_agent), -1 when none.
  std::vector<int> pinned;
  // Per task: the tasks that must come before it / after it (transitively, all in its group).
  std::vector<std::vector<int>> ancestors, descendants;
  // Per task: the tasks it shares a pair with (direct predecessors and successors).
  std::vector<std::vector<int>> linked;

  std::size_t size() const { return members.size(); }
  // Whether agent `a` of `problem` may take group g: every capability, and the group's pin.
  bool canTake(const PlanningProblem& problem, int a, int g) const {
    return (problem.agents[a].capabilities & needs[g]) == needs[g] && (pinned[g] < 0 || pinned[g] == a);
  }
};

// Throws MissionError (naming `source`) for a cycle, an index out of range, or a group that two
// different pins bind.
PrecedenceGroups precedenceGroups(const PlanningProblem& problem, const std::string& source);

// The pairs (task, successor) `routes` break: on different agents, or out of order; and tasks on
// an agent other than their pin (reported as (task, -1)).
std::vector<std::pair<int, int>> brokenPrecedence(const PlanningProblem& problem, const std::vector<Route>& routes);

// The mission's groups, in mission task indices (those of its initial problem).
PrecedenceGroups missionGroups(const Mission& mission);

// Local repair moves linked tasks as one unit (docs/design.md §14): the unit of `task` is the
// uncompleted tasks it reaches through pairs whose two tasks are both uncompleted (a completed
// task links nothing: once done it is satisfied, exactly as in the re-planning problem), in the
// group's order. `task` itself belongs to it unless completed; from a completed `task` the walk
// still starts (what is left of a unit whose head got done). A task alone is its own unit.
std::vector<int> pendingUnit(const PrecedenceGroups& groups, int task, const std::vector<bool>& completed);
// One task per unit among `tasks`, the unit's first (its head), in the order the units first
// appear: what a negotiation round negotiates. Every agent computes the same heads from the same
// completed tasks, so a unit's lock is its head's.
std::vector<int> unitHeads(const PrecedenceGroups& groups, const std::vector<int>& tasks, const std::vector<bool>& completed);
// The capabilities a unit needs.
CapabilityMask unitNeeds(const Mission& mission, const std::vector<int>& unit);

}  // namespace glocal
