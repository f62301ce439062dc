#pragma once
// The seed implementation's agent grow and agent shrink, written the naive way (a list of
// segments, one vector insert per re-allocated task). The optimised Mutator works on flat arrays;
// these are the oracle it must match gene for gene and random draw for random draw, so the GA's
// plans stay bit-identical to those of the seed implementation.
#include "glocal_core/planning_problem.h"
#include "glocal_core/rng.h"
#include "glocal_planner/chromosome.h"

namespace glocal_test {
bool referenceGrow(const glocal::PlanningProblem& problem, glocal_planner::Genes& genes, glocal::Rng& rng);
bool referenceShrink(const glocal::PlanningProblem& problem, glocal_planner::Genes& genes, glocal::Rng& rng);
}  // namespace glocal_test
