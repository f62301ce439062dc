#pragma once
// What a local repair round would give, predicted from the world state the round starts from
// (docs/design.md §11). Every reply of a round comes from the responders' state at the notice
// (AgentCore's snapshot), which is exactly what that world state shows, so every survivor can
// work out the whole round — who wins which task, and the routes that follow — without asking
// anybody, and all of them get the same answer. The adaptive approach decides on it.
#include <vector>

#include "glocal_agent/agent_core.h"
#include "glocal_core/mission.h"
#include "glocal_core/run_config.h"

namespace glocal_agent {

struct RepairForecast {
  // Longest remaining route of the agents live before the failure, failed agent's included [s].
  double current_s = 0.0;
  // Longest remaining route once the round's winners have inserted their tasks [s]; infinity
  // when some task would find no winner (the round would fail and call the planner anyway).
  double local_s = 0.0;
  // A quick estimate of a global re-plan's result [s]: the current plan's remaining makespan
  // with the failed agent's share spread over the agents left (current x live before / live
  // after; a partial failure loses no agent: current).
  double planner_s = 0.0;
  std::size_t tasks = 0;          // tasks the round is about
  // Agents that have failed so far, fully or partly, this failure's victim included (an agent
  // failing twice counts once).
  int failures_so_far = 0;
};

// `dispositions`: w_i(t) of every mission agent. `partial`: the failed agent lost a capability
// and stays (world.lost already shows it, or `lost_capability` >= 0 adds it). `insertion`: how the
// winners' routes take their tasks (agent/won_task_insertion, as AgentCore::tick does).
// `victim_stays` (a blocked task, motion: navigation): the failed agent stays with every
// capability, and is not forecast to win the tasks (it could not reach them).
RepairForecast forecastRepair(const glocal::Mission& mission, const WorldView& world, const std::vector<int>& tasks,
                              int failed_agent, int lost_capability, const std::vector<double>& dispositions,
                              glocal::WonTaskInsertion insertion = glocal::WonTaskInsertion::Cheapest,
                              bool victim_stays = false);

}  // namespace glocal_agent

namespace glocal_agent {
// w_i(t) of every mission agent (agent/willingness, agent/willingness_by_agent).
std::vector<double> teamDispositions(const glocal::Mission& mission, const glocal::RunConfig& config);
}  // namespace glocal_agent
