#include "test_helpers.h"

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

}  // namespace glocal_test
