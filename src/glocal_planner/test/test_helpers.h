#pragma once
#include <cstdint>

#include <vector>

#include "glocal_core/planning_problem.h"
#include "glocal_planner/chromosome.h"

namespace glocal_test {
// A random feasible planning problem: `agents` agents, `tasks` tasks, `capabilities` kinds,
// some agents mid-mission (ready time, fixed task) when `mid_mission`.
glocal::PlanningProblem randomProblem(std::uint64_t seed, int agents, int tasks, int capabilities,
                                      bool return_to_start, bool mid_mission = false);
// Adds random precedence to `p`: chains of 2-4 tasks and some in-trees (two tasks before one), each
// group doable by one agent (its tasks' capabilities are set to ones that agent has); some groups
// pinned to that agent when `pins`. Returns the number of pairs.
// The task genes of a chromosome, sorted (which tasks it holds, whatever the order).
std::vector<int> sortedTasks(const glocal::PlanningProblem& p, const glocal_planner::Genes& genes);
int addRandomPrecedence(glocal::PlanningProblem& p, std::uint64_t seed, bool pins);
// The ECTSP extensions at random: 1-3 depots, objective weights {1, 0.1}, and per-agent speeds
// when `speeds`.
void addRandomExtensions(glocal::PlanningProblem& p, std::uint64_t seed, bool speeds);
}  // namespace glocal_test
