#include "glocal_agent/repair_forecast.h"

#include <optional>

#include <algorithm>
#include <limits>

#include "glocal_agent/route_executor.h"
#include "glocal_agent/willingness.h"
#include "glocal_core/route_time.h"

namespace glocal_agent {

namespace {
double routeTime_s(const glocal::Mission& mission, const glocal::Vec2& from, const std::vector<int>& route) {
  // The world state does not say how much work is done on the current task: a forecast ignores it.
  return glocal::remainingRouteTime_s(mission, from, route, -1, 0.0, glocal::WayHome::Excluded, from);
}
}  // namespace

namespace {
// Who is live and what each can still do after the failure.
struct Team {
  std::vector<glocal::CapabilityMask> can;
  std::vector<bool> live;
};

// The round: every reply from the responders' state at the notice, ties to the smaller name.
// The tasks each agent wins, or nothing when a task finds no helper.
std::optional<std::vector<std::vector<int>>> roundWinners(const glocal::Mission& mission, const WorldView& world,
                                                          const std::vector<int>& tasks, const Team& team,
                                                          const std::vector<std::vector<glocal::Vec2>>& allocated,
                                                          const std::vector<double>& dispositions) {
  const std::size_t n = mission.agents.size();
  std::vector<std::vector<int>> won(n);
  for (int task : tasks) {
    std::vector<Reply> replies;
    for (std::size_t a = 0; a < n; ++a) {
      if (!team.live[a]) continue;
      const glocal::Task& t = mission.tasks[task];
      replies.push_back(Reply{mission.agents[a].name, willingness(team.can[a], t.capability, dispositions[a]),
                              utility(world.positions[a], allocated[a], t.position, mission.travel())});
    }
    const auto winner = chooseWinner(replies);
    if (!winner) return std::nullopt;
    won[mission.agentIndex(winner->agent)].push_back(task);
  }
  return won;
}
}  // namespace

RepairForecast forecastRepair(const glocal::Mission& mission, const WorldView& world, const std::vector<int>& tasks,
                              int failed_agent, int lost_capability, const std::vector<double>& dispositions,
                              glocal::WonTaskInsertion insertion, bool victim_stays) {
  const std::size_t n = mission.agents.size();
  RepairForecast f;
  f.tasks = tasks.size();
  const bool partial = lost_capability >= 0;
  Team team{std::vector<glocal::CapabilityMask>(n), std::vector<bool>(n)};
  std::size_t live_before = 0;
  for (std::size_t a = 0; a < n; ++a) {
    team.can[a] = mission.agents[a].capabilities & ~world.lost[a];
    team.live[a] = !world.broken[a] && (partial || victim_stays || static_cast<int>(a) != failed_agent);
    live_before += !world.broken[a] || static_cast<int>(a) == failed_agent;
    f.failures_so_far += world.broken[a] || world.lost[a] != 0 || static_cast<int>(a) == failed_agent;
    if (!world.broken[a] || static_cast<int>(a) == failed_agent) {
      f.current_s = std::max(f.current_s, routeTime_s(mission, world.positions[a], world.allocated[a]));
    }
  }
  if (partial) team.can[failed_agent] &= ~(glocal::CapabilityMask{1} << lost_capability);
  if (victim_stays) team.can[failed_agent] = 0;  // it replies unwilling for the tasks it could not reach
  const std::size_t live_after = static_cast<std::size_t>(std::count(team.live.begin(), team.live.end(), true));
  f.planner_s = live_after == 0 ? std::numeric_limits<double>::infinity()
                                : f.current_s * static_cast<double>(live_before) / static_cast<double>(live_after);

  std::vector<bool> repaired(mission.tasks.size(), false);
  for (int task : tasks) repaired[task] = true;
  std::vector<std::vector<glocal::Vec2>> allocated(n);
  std::vector<std::vector<int>> routes(n);
  for (std::size_t a = 0; a < n; ++a) {
    for (int k : world.allocated[a]) {
      if (static_cast<int>(a) == failed_agent && repaired[k]) continue;  // a partial victim drops them
      routes[a].push_back(k);
      allocated[a].push_back(mission.tasks[k].position);
    }
  }
  auto won = roundWinners(mission, world, tasks, team, allocated, dispositions);
  if (!won) {
    f.local_s = std::numeric_limits<double>::infinity();
    return f;
  }
  // Won tasks join the route as AgentCore::tick inserts them: cheapest place (or appended), in
  // task order.
  for (std::size_t a = 0; a < n; ++a) {
    if (!team.live[a]) continue;
    RouteExecutor route(mission, world.positions[a]);
    route.setRoute(routes[a]);
    std::sort((*won)[a].begin(), (*won)[a].end());
    for (int task : (*won)[a]) route.take({task}, insertion);
    f.local_s = std::max(f.local_s, routeTime_s(mission, world.positions[a],
                                                std::vector<int>(route.route().begin(), route.route().end())));
  }
  return f;
}

}  // namespace glocal_agent

namespace glocal_agent {
std::vector<double> teamDispositions(const glocal::Mission& mission, const glocal::RunConfig& config) {
  std::vector<double> w;
  for (const auto& agent : mission.agents) {
    w.push_back(config.dispositionOf(agent.name));
  }
  return w;
}
}  // namespace glocal_agent
