#pragma once
#include <cstdint>

#include "glocal_core/planning_problem.h"

namespace glocal_test {
// A random feasible planning problem: `agents` agents, `tasks` tasks, `capabilities` kinds,
// some agents mid-mission (ready time, fixed task) when `mid_mission`.
glocal::PlanningProblem randomProblem(std::uint64_t seed, int agents, int tasks, int capabilities,
                                      bool return_to_start, bool mid_mission = false);
}  // namespace glocal_test
