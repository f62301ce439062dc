#include "glocal_core/planning_problem.h"

#include <cmath>

#include "glocal_core/mission_error.h"
#include "glocal_core/precedence.h"
#include "glocal_core/route_time.h"

namespace glocal {

namespace {
const char* kProgressSource = "(mission progress)";

PlanningTask planningTask(const Mission& mission, int t) {
  const Task& task = mission.tasks[t];
  PlanningTask pt;
  pt.mission_index = t;
  pt.position = task.position;
  pt.capability = task.capability;
  pt.duration_s = task.duration_s;
  return pt;
}
}  // namespace

namespace {
// The pairs among the pending tasks, in planning indices. A completed predecessor is satisfied; a
// predecessor in progress binds its pending successors to the agent doing it (they come after it,
// as that agent's fixed task is first). Every group then needs one live agent that can do it all.
void addPrecedence(const Mission& mission, const MissionProgress& progress, const std::vector<int>& fixed_on,
                   PlanningProblem& problem) {
  std::vector<int> planning_index(mission.tasks.size(), -1);
  for (std::size_t k = 0; k < problem.tasks.size(); ++k) planning_index[problem.tasks[k].mission_index] = static_cast<int>(k);
  for (std::size_t t = 0; t < mission.tasks.size(); ++t) {
    for (int s : mission.tasks[t].before) {
      const int ps = planning_index[s];
      if (ps < 0 || progress.completed[t]) continue;  // successor done or in progress; or predecessor done
      if (planning_index[t] >= 0) {
        problem.tasks[planning_index[t]].before.push_back(ps);
      } else if (fixed_on[t] >= 0) {
        int& pin = problem.tasks[ps].pinned_agent;
        if (pin >= 0 && pin != fixed_on[t]) {
          throw MissionError(kProgressSource, "tasks[" + std::to_string(s) + "]", mission.tasks[s].name,
                             "two of its predecessors are in progress on different agents");
        }
        pin = fixed_on[t];
      }
    }
  }
  const PrecedenceGroups groups = precedenceGroups(problem, kProgressSource);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (groups.members[g].size() < 2 && groups.pinned[g] < 0) continue;  // a lone task: checked above
    bool someone = false;
    for (std::size_t a = 0; a < problem.agents.size(); ++a) someone = someone || groups.canTake(problem, static_cast<int>(a), static_cast<int>(g));
    if (someone) continue;
    std::string names;
    for (int t : groups.members[g]) names += (names.empty() ? "" : ", ") + mission.tasks[problem.tasks[t].mission_index].name;
    throw MissionError(kProgressSource, "tasks", names,
                       groups.pinned[g] >= 0 ? "linked by precedence to a task in progress whose agent cannot do them all"
                                             : "linked by precedence, and no live agent can do them all: the mission is infeasible");
  }
}
}  // namespace

bool PlanningProblem::hasPrecedence() const {
  for (const PlanningTask& t : tasks) {
    if (!t.before.empty() || t.pinned_agent >= 0) return true;
  }
  return false;
}

bool PlanningProblem::isPaperProblem() const {
  if (!depots.empty() || makespan_weight != 1.0 || sum_weight != 0.0 || hasPrecedence()) return false;
  for (std::size_t a = 0; a < agents.size(); ++a) {
    if (speedOf(static_cast<int>(a)) != v_max) return false;
  }
  return true;
}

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
  problem.depots = mission.depots;
  problem.map = mission.map;
  problem.makespan_weight = mission.objective.makespan;
  problem.sum_weight = mission.objective.sum;

  std::vector<bool> fixed(mission.tasks.size(), false);
  std::vector<int> fixed_on(mission.tasks.size(), -1);  // planning agent whose task in progress it is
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
    pa.speed = mission.speedOf(static_cast<int>(a));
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
      pa.ready_time_s = travelTime_s(mission.travel(), p.position, task.position, pa.speed) +
                        std::max(0.0, task.duration_s - p.work_done_s);
      fixed[t] = true;
      fixed_on[t] = static_cast<int>(problem.agents.size());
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
  addPrecedence(mission, progress, fixed_on, problem);
  return problem;
}

}  // namespace glocal
