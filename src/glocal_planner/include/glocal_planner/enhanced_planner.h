#pragma once
// mode: enhanced — not the paper's algorithm: a ruin-and-recreate large-neighbourhood search on
// the problem's objective (the makespan, or makespan and sum weighted). Start: greedy insertion
// minimizing the objective. Each iteration removes a few tasks (random or mutually close ones,
// whole precedence groups), re-inserts each group where the objective (then the added time) grows
// least among the agents that can take it, 2-opts the touched routes from the tasks whose edges
// changed, without reversing a linked pair (one move in 50 then exchanges stretches between the
// longest route and another: tail exchanges), and keeps the result when it is no worse than the
// current one by a shrinking tolerance. After 10000 iterations without a new best it goes back
// to the best state; the third time in a row it starts afresh from a new greedy insertion
// instead (keeping the best). Capabilities, pins and precedence hold at every step.
// Runs 10 x `generations` iterations, or until `time_limit_s` when that is set.
#include "glocal_core/planning_problem.h"
#include "glocal_planner/ga_params.h"
#include "glocal_planner/genetic_planner.h"

namespace glocal_planner {

PlanResult planEnhanced(const glocal::PlanningProblem& problem, const GaParams& params);

}  // namespace glocal_planner
