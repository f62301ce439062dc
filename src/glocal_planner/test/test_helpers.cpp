#include "test_helpers.h"

#include <algorithm>
#include <vector>

#include "glocal_core/rng.h"

namespace glocal_test {

glocal::PlanningProblem randomProblem(std::uint64_t seed, int agents, int tasks, int capabilities,
                                      bool return_to_start, bool mid_mission) {
  glocal::Rng rng(seed);
  glocal::PlanningProblem p;
  p.v_max = 1.0 + rng.uniform() * 9.0;
  p.return_to_start = return_to_start;
  glocal::CapabilityMask all = 0;
  for (int a = 0; a < agents; ++a) {
    glocal::PlanningAgent agent;
    agent.mission_index = a;
    agent.start = {rng.uniform(0, 100), rng.uniform(0, 100)};
    agent.home = mid_mission ? glocal::Vec2{rng.uniform(0, 100), rng.uniform(0, 100)} : agent.start;
    agent.ready_time_s = mid_mission && rng.chance(0.5) ? rng.uniform(0, 30) : 0.0;
    agent.capabilities = 1 + rng.below((1u << capabilities) - 1);  // non-empty subset
    all |= agent.capabilities;
    p.agents.push_back(agent);
  }
  for (int t = 0; t < tasks; ++t) {
    glocal::PlanningTask task;
    task.mission_index = t;
    task.position = {rng.uniform(0, 100), rng.uniform(0, 100)};
    do {
      task.capability = static_cast<int>(rng.below(capabilities));
    } while (!glocal::canDo(all, task.capability));
    task.duration_s = rng.uniform(0, 10);
    p.tasks.push_back(task);
  }
  return p;
}

std::vector<int> sortedTasks(const glocal::PlanningProblem& p, const glocal_planner::Genes& genes) {
  std::vector<int> tasks;
  const glocal_planner::GeneCodec codec(static_cast<int>(p.tasks.size()));
  for (int x : genes) {
    if (!codec.isAgent(x)) tasks.push_back(x);
  }
  std::sort(tasks.begin(), tasks.end());
  return tasks;
}

int addRandomPrecedence(glocal::PlanningProblem& p, std::uint64_t seed, bool pins) {
  glocal::Rng rng(seed * 7919 + 13);
  const int n = static_cast<int>(p.tasks.size());
  std::vector<int> order(n);
  for (int t = 0; t < n; ++t) order[t] = t;
  for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rng.below(static_cast<std::uint32_t>(i + 1))]);
  int pairs = 0;
  std::size_t next = 0;
  while (next + 2 <= order.size() && rng.chance(0.7)) {
    const int length = std::min<int>(2 + static_cast<int>(rng.below(3)), static_cast<int>(order.size() - next));
    std::vector<int> group(order.begin() + static_cast<long>(next), order.begin() + static_cast<long>(next) + length);
    next += static_cast<std::size_t>(length);
    const int agent = static_cast<int>(rng.below(static_cast<std::uint32_t>(p.agents.size())));
    std::vector<int> caps;
    for (int c = 0; c < 32; ++c) {
      if (glocal::canDo(p.agents[agent].capabilities, c)) caps.push_back(c);
    }
    for (int t : group) p.tasks[t].capability = caps[rng.below(static_cast<std::uint32_t>(caps.size()))];
    // A chain g0 -> g1 -> ...; for three or more, sometimes an in-tree: g0 and g1 both before g2.
    const bool tree = length >= 3 && rng.chance(0.3);
    for (int i = 0; i + 1 < length; ++i) {
      const int to = tree && i == 0 ? group[2] : group[i + 1];
      p.tasks[group[i]].before.push_back(to);
      ++pairs;
    }
    if (pins && rng.chance(0.3)) p.tasks[group[1]].pinned_agent = agent;
  }
  return pairs;
}

void addRandomExtensions(glocal::PlanningProblem& p, std::uint64_t seed, bool speeds) {
  glocal::Rng rng(seed * 104729 + 7);
  const int depots = 1 + static_cast<int>(rng.below(3));
  for (int d = 0; d < depots; ++d) p.depots.push_back({rng.uniform(0, 100), rng.uniform(0, 100)});
  p.makespan_weight = 1.0;
  p.sum_weight = 0.1;
  if (speeds) {
    for (auto& a : p.agents) a.speed = p.v_max * (0.3 + rng.uniform());
  }
}

}  // namespace glocal_test
