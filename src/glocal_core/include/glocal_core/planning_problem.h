#pragma once
// What the planner optimises: live agents at their current positions (with the time until they
// are free) and the tasks still to do. Built for the start of a mission or from a mid-mission
// state (re-planning), so the GA never needs to know which of the two it is solving.
#include <memory>
#include <vector>

#include "glocal_core/mission.h"

namespace glocal {

struct PlanningAgent {
  int mission_index = -1;       // index into Mission::agents
  Vec2 start;                   // where its free route starts [m]
  Vec2 home;                    // where a closed tour must end [m] (mission start position)
  double ready_time_s = 0.0;    // time before the free route can start (task in progress) [s]
  int fixed_task = -1;          // mission task index kept first (in progress), -1 when none
  CapabilityMask capabilities = 0;
  double speed = 0.0;           // [m/s]; 0: the problem's v_max (PlanningProblem::speedOf)
};

struct PlanningTask {
  int mission_index = -1;       // index into Mission::tasks
  Vec2 position;                // [m]
  int capability = -1;
  double duration_s = 0.0;      // [s]
  // Precedence (docs/design.md §14): planning-task indices this task must come before, on the same
  // agent. Completed predecessors are gone from the problem: they count as satisfied.
  std::vector<int> before{};
  // Planning agent that must do this task, -1 when any capable one may: a predecessor is that
  // agent's task in progress (its fixed_task), so the task is bound to it.
  int pinned_agent = -1;
};

struct PlanningProblem {
  double v_max = 10.0;          // [m/s]
  bool return_to_start = false;
  std::vector<PlanningAgent> agents;
  std::vector<PlanningTask> tasks;
  // Destination depots [m]: with any, a route ends at the one nearest its last stop (its start for
  // an empty route) and return_to_start does not apply.
  std::vector<Vec2> depots{};
  // Objective = makespan_weight * max route time + sum_weight * sum of the route times.
  double makespan_weight = 1.0;
  double sum_weight = 0.0;
  // The mission's grid map (travel.h): travel times follow its free paths. Null: straight lines.
  std::shared_ptr<const GridTravel> map{};

  double speedOf(int agent) const { return agents[agent].speed > 0.0 ? agents[agent].speed : v_max; }
  bool hasPrecedence() const;
  // The paper's problem: makespan only, one speed, no depots, no precedence (the planner's fast paths).
  bool isPaperProblem() const;
};

// Where each mission agent stands mid-mission.
struct AgentProgress {
  Vec2 position;                // current position [m]
  bool broken = false;
  int task_in_progress = -1;    // mission task index it is travelling to / working on, or -1
  double work_done_s = 0.0;     // on-site work already done on task_in_progress [s]
  CapabilityMask lost = 0;      // capabilities lost in partial failures
};

struct MissionProgress {
  std::vector<AgentProgress> agents;   // one per mission agent
  std::vector<bool> completed;         // one per mission task
};

// Every agent at its start, every task pending.
PlanningProblem initialProblem(const Mission& mission);

// Re-planning state: broken agents excluded, completed tasks removed, a task in progress kept with
// its (live) owner as `fixed_task` (its remaining travel and work become `ready_time_s`).
// Throws MissionError when a pending task has no live capable agent (the state is infeasible) or
// the progress does not match the mission.
PlanningProblem replanningProblem(const Mission& mission, const MissionProgress& progress);

// Progress at the very start: agents at their positions, nothing done.
MissionProgress startProgress(const Mission& mission);

}  // namespace glocal
