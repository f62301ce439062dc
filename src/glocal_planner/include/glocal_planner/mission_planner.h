#pragma once
// Plans of a run, as the planner node publishes them and the simulator uses them: every plan
// (the initial one is plan 0, then one per re-plan) has its own random stream derived from the
// GA seed and the run seed, so one run seed fixes every plan of a run.
#include <cstdint>

#include "glocal_core/mission.h"
#include "glocal_core/plan.h"
#include "glocal_core/planning_problem.h"
#include "glocal_core/run_config.h"
#include "glocal_planner/ga_params.h"

namespace glocal_planner {

// The seed of plan `plan_id` of a stream seeded with `seed`.
constexpr std::uint64_t planSeed(std::uint64_t seed, std::uint64_t plan_id) { return seed * 1000003ULL + plan_id; }

// The GA parameters of a run: the configured ones, their seed combined with the run seed.
GaParams runGaParams(GaParams configured, std::uint64_t run_seed);

// Plan `plan_id` of the run for `problem` (the initial problem or a re-planning one).
glocal::Plan planMission(const glocal::Mission& mission, const glocal::PlanningProblem& problem, const GaParams& run_ga,
                         std::uint64_t plan_id);

// Plan 0 of a run: the GA's plan of the whole mission — or, under approach agents, the empty
// allocation (every route empty, no GA run): the agents allocate the mission themselves in the
// round of tick 0 (docs/design.md §11).
glocal::Plan initialPlan(const glocal::Mission& mission, glocal::Approach approach, const GaParams& run_ga);

}  // namespace glocal_planner
