// The speed work must not change a single plan: incremental evaluation equals full evaluation after
// every mutation, the flat-array grow and shrink equal the seed implementation's, and the GA gives
// the seed implementation's makespans to the last bit.
#include <gtest/gtest.h>

#include "glocal_core/rng.h"
#include "glocal_planner/chromosome.h"
#include "glocal_planner/evaluator.h"
#include "glocal_planner/genetic_planner.h"
#include "glocal_planner/mutations.h"
#include "reference_mutations.h"
#include "test_helpers.h"

using namespace glocal_planner;

namespace {
glocal::PlanningProblem problemFor(std::uint64_t seed) {
  glocal::Rng rng(seed);
  const int agents = 1 + static_cast<int>(rng.below(12));
  const int tasks = 1 + static_cast<int>(rng.below(60));
  return glocal_test::randomProblem(seed, agents, tasks, 1 + static_cast<int>(rng.below(4)), rng.chance(0.5),
                                    rng.chance(0.5));
}
}  // namespace

TEST(IncrementalEvaluation, EqualsFullEvaluationOnEveryMutation) {
  int retimed_partially = 0, retimed_fully = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const auto p = problemFor(seed);
    const Evaluator evaluator(p);
    Mutator mutator(p);
    glocal::Rng rng(seed * 7);
    Genes genes = randomChromosome(p, rng);
    Starts starts = agentGenePositions(p, genes);
    std::vector<double> times(p.agents.size()), fresh(p.agents.size());
    ASSERT_EQ(evaluator.timeRoutes(genes, starts, times.data()), evaluator.objective(genes)) << seed;
    for (int step = 0; step < 60; ++step) {
      bool changed = false;
      switch (step % 5) {  // each operator on its own, and the GA's mixed pick
        case 0: changed = mutator.taskSwap(genes, starts, rng); break;
        case 1: changed = mutator.taskInsert(genes, starts, rng); break;
        case 2: changed = mutator.agentShrink(genes, starts, rng); break;
        case 3: changed = mutator.agentGrow(genes, starts, rng); break;
        default: changed = mutator.mutate(genes, starts, rng); break;
      }
      if (!changed) continue;
      const double incremental = evaluator.retime(genes, starts, times.data(), mutator.lastChange());
      (mutator.lastChange().all ? retimed_fully : retimed_partially)++;
      // Exact equality: the same additions in the same order, not merely close.
      ASSERT_EQ(incremental, evaluator.objective(genes)) << "seed " << seed << " step " << step;
      evaluator.timeRoutes(genes, starts, fresh.data());
      ASSERT_EQ(times, fresh) << "route times, seed " << seed << " step " << step;
    }
  }
  EXPECT_GT(retimed_partially, 5000);
  EXPECT_GT(retimed_fully, 5000);
}

TEST(IncrementalEvaluation, FourChainTimingEqualsOneRouteAtATime) {
  // Long chromosomes with many agents, so every chain split and tail length occurs.
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const auto p = glocal_test::randomProblem(seed, 1 + static_cast<int>(seed % 25), 20 + static_cast<int>(seed % 180),
                                              3, seed % 2 == 0, seed % 3 == 0);
    const Evaluator evaluator(p);
    glocal::Rng rng(seed);
    const Genes genes = randomChromosome(p, rng);
    std::vector<double> times(p.agents.size());
    ASSERT_EQ(evaluator.timeRoutes(genes, agentGenePositions(p, genes), times.data()), evaluator.objective(genes)) << seed;
  }
}

TEST(ReferenceMutations, GrowAndShrinkMatchTheSeedImplementation) {
  int grown = 0, shrunk = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const auto p = problemFor(seed);
    Mutator mutator(p);
    glocal::Rng rng(seed);
    Genes genes = randomChromosome(p, rng);
    for (int step = 0; step < 40; ++step) {
      const bool grow = step % 2 == 1;
      Genes expected = genes;
      glocal::Rng expected_rng = rng;
      const bool expected_changed = grow ? glocal_test::referenceGrow(p, expected, expected_rng)
                                         : glocal_test::referenceShrink(p, expected, expected_rng);
      Starts starts = agentGenePositions(p, genes);
      const bool changed = grow ? mutator.agentGrow(genes, starts, rng) : mutator.agentShrink(genes, starts, rng);
      ASSERT_EQ(changed, expected_changed) << "seed " << seed << " step " << step;
      ASSERT_EQ(genes, expected) << (grow ? "grow" : "shrink") << ", seed " << seed << " step " << step;
      ASSERT_EQ(rng.next(), expected_rng.next()) << "random draws differ, seed " << seed << " step " << step;
      (grow ? grown : shrunk) += changed;
    }
  }
  EXPECT_GT(grown, 1000);
  EXPECT_GT(shrunk, 1000);
}

TEST(ReferenceMutations, GeneticPlannerGivesTheSeedImplementationsMakespans) {
  // Recorded with the seed implementation (commit 9f524ed, before the speed work): population 100,
  // 400 generations, open and closed tours, with and without agents mid-mission.
  struct Case {
    std::uint64_t seed;
    int agents, tasks, capabilities;
    bool closed, mid_mission;
    double makespan;
  };
  const Case cases[] = {{101, 6, 40, 3, true, false, 267.29726092674082},
                        {102, 8, 60, 4, true, true, 103.04858550563249},
                        {103, 5, 30, 2, false, true, 83.094853081984766},
                        {104, 10, 80, 4, false, false, 85.912714633621334}};
  for (const Case& c : cases) {
    const auto p = glocal_test::randomProblem(c.seed, c.agents, c.tasks, c.capabilities, c.closed, c.mid_mission);
    GaParams params;
    params.population = 100;
    params.generations = 400;
    params.seed = c.seed;
    EXPECT_EQ(GeneticPlanner(params).plan(p).makespan_s, c.makespan) << "case " << c.seed;
  }
}
