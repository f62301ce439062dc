#include "glocal_core/planning_problem.h"

#include <cmath>

#include "glocal_core/mission_error.h"
#include "glocal_core/route_time.h"

namespace glocal {

namespace {
const char* kProgressSource = "(mission progress)";

PlanningTask planningTask(const Mission& mission, int t) {
  const Task& task = mission.tasks[t];
  return PlanningTask{t, task.position, task.capability, task.duration_s};
}
}  // namespace

MissionProgress startProgress(const Mission& mission) {
  MissionProgress progress;
  for (const Agent& a : mission.agents) progress.agents.push_back(AgentProgress{a.position, false, -1, 0.0});
  progress.completed.assign(mission.tasks.size(), false);
  return progress;
}

PlanningProblem initialProblem(const Mission& mission) {
  return replanningProblem(mission, startProgress(mission));
}

PlanningProblem replanningProblem(const Mission& mission, const MissionProgress& progress) {
  if (progress.agents.size() != mission.agents.size() || progress.completed.size() != mission.tasks.size()) {
    throw MissionError(kProgressSource, "agents/completed",
                       std::to_string(progress.agents.size()) + "/" + std::to_string(progress.completed.size()),
                       "progress does not match the mission's agents/tasks");
  }
  PlanningProblem problem;
  problem.v_max = mission.v_max;
  problem.return_to_start = mission.return_to_start;

  std::vector<bool> fixed(mission.tasks.size(), false);
  CapabilityMask live = 0;
  for (std::size_t a = 0; a < mission.agents.size(); ++a) {
    const AgentProgress& p = progress.agents[a];
    if (p.broken) continue;
    const Agent& agent = mission.agents[a];
    PlanningAgent pa;
    pa.mission_index = static_cast<int>(a);
    pa.start = p.position;
    pa.home = agent.position;
    pa.capabilities = agent.capabilities & ~p.lost;
    const int t = p.task_in_progress;
    if (t >= 0 && !progress.completed.at(t)) {
      if (t >= static_cast<int>(mission.tasks.size()) || fixed[t]) {
        throw MissionError(kProgressSource, "agents[" + std::to_string(a) + "].task_in_progress",
                           std::to_string(t), "unknown task or held by two agents");
      }
      const Task& task = mission.tasks[t];
      // The task stays with its owner: the free route starts at the task once it is finished.
      pa.fixed_task = t;
      pa.start = task.position;
      pa.ready_time_s = travelTime_s(p.position, task.position, mission.v_max) +
                        std::max(0.0, task.duration_s - p.work_done_s);
      fixed[t] = true;
    }
    live |= pa.capabilities;
    problem.agents.push_back(pa);
  }
  for (std::size_t t = 0; t < mission.tasks.size(); ++t) {
    if (progress.completed[t] || fixed[t]) continue;
    if (!canDo(live, mission.tasks[t].capability)) {
      throw MissionError(kProgressSource, "tasks[" + std::to_string(t) + "]", mission.tasks[t].name,
                         "no live agent has capability '" + mission.capabilities[mission.tasks[t].capability] +
                             "': the mission is infeasible");
    }
    problem.tasks.push_back(planningTask(mission, static_cast<int>(t)));
  }
  if (problem.agents.empty()) {
    throw MissionError(kProgressSource, "agents", "all broken", "no live agent is left");
  }
  return problem;
}

}  // namespace glocal
