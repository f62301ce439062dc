// Property tests: every mutation keeps every chromosome feasible, over thousands of seeded cases.
#include <gtest/gtest.h>

#include "glocal_core/rng.h"
#include "glocal_core/routes.h"
#include "glocal_core/travel_table.h"
#include "glocal_planner/chromosome.h"
#include "glocal_planner/evaluator.h"
#include "glocal_planner/mutations.h"
#include "test_helpers.h"

using namespace glocal_planner;

namespace {
// `prepare` runs before each step (outside the checked operator), e.g. to make room for a grow.
// Every step must keep the chromosome feasible, keep its task set, and leave the agent gene
// positions it maintains equal to a fresh scan.
template <typename Op, typename Prepare>
void checkOperator(const char* name, Op op, Prepare prepare) {
  int applied = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    glocal::Rng rng(seed);
    const int agents = 1 + static_cast<int>(rng.below(10));
    const int tasks = 1 + static_cast<int>(rng.below(40));
    const auto p = glocal_test::randomProblem(seed, agents, tasks, 1 + static_cast<int>(rng.below(4)),
                                              rng.chance(0.5), rng.chance(0.5));
    Mutator mutator(p);
    Genes genes = randomChromosome(p, rng);
    Starts starts = agentGenePositions(p, genes);
    ASSERT_TRUE(isFeasible(p, genes)) << "random chromosome, seed " << seed;
    for (int step = 0; step < 30; ++step) {
      prepare(mutator, genes, starts, rng);
      const Genes before = genes;
      const bool changed = op(mutator, genes, starts, rng);
      ASSERT_TRUE(isFeasible(p, genes)) << name << " seed " << seed << " step " << step;
      ASSERT_EQ(glocal_test::sortedTasks(p, genes), glocal_test::sortedTasks(p, before)) << name;
      ASSERT_EQ(starts, agentGenePositions(p, genes)) << name << " seed " << seed << " step " << step;
      if (!changed) {
        ASSERT_EQ(genes, before) << name << " reported no change but changed the genes";
      }
      applied += changed;
    }
  }
  EXPECT_GT(applied, 1000) << name << " hardly ever applies";
}

template <typename Op>
void checkOperator(const char* name, Op op) {
  checkOperator(name, op, [](Mutator&, Genes&, Starts&, glocal::Rng&) {});
}
}  // namespace

TEST(Mutations, TaskSwapKeepsFeasibility) {
  checkOperator("taskSwap", [](Mutator& m, Genes& g, Starts& s, glocal::Rng& r) { return m.taskSwap(g, s, r); });
}
TEST(Mutations, TaskInsertKeepsFeasibility) {
  checkOperator("taskInsert", [](Mutator& m, Genes& g, Starts& s, glocal::Rng& r) { return m.taskInsert(g, s, r); });
}
TEST(Mutations, AgentGrowKeepsFeasibility) {
  // Interleave shrinks so there is always an unused agent to grow.
  checkOperator(
      "agentGrow", [](Mutator& m, Genes& g, Starts& s, glocal::Rng& r) { return m.agentGrow(g, s, r); },
      [](Mutator& m, Genes& g, Starts& s, glocal::Rng& r) { m.agentShrink(g, s, r); });
}
TEST(Mutations, AgentShrinkKeepsFeasibility) {
  checkOperator(
      "agentShrink", [](Mutator& m, Genes& g, Starts& s, glocal::Rng& r) { return m.agentShrink(g, s, r); },
      [](Mutator& m, Genes& g, Starts& s, glocal::Rng& r) { m.agentGrow(g, s, r); });
}
TEST(Mutations, MixedKeepsFeasibility) {
  checkOperator("mutate", [](Mutator& m, Genes& g, Starts& s, glocal::Rng& r) { return m.mutate(g, s, r); });
}

TEST(Mutations, ShrinkRefusesWhenOnlyTheVictimIsCapable) {
  glocal::PlanningProblem p;
  p.agents = {{0, {0, 0}, {0, 0}, 0, -1, 0b01}, {1, {1, 1}, {1, 1}, 0, -1, 0b10}};
  p.tasks = {{0, {2, 2}, 0, 1.0}, {1, {3, 3}, 1, 1.0}};
  Mutator mutator(p);
  Genes genes = {2, 0, 3, 1};  // agent 0: task 0; agent 1: task 1
  Starts starts = {0, 2};
  glocal::Rng rng(1);
  EXPECT_FALSE(mutator.agentShrink(genes, starts, rng));
  EXPECT_EQ(genes, (Genes{2, 0, 3, 1}));
  EXPECT_FALSE(mutator.taskSwap(genes, starts, rng));  // neither can do the other's task
}

TEST(Evaluator, EqualsCoreMakespan) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    glocal::Rng rng(seed);
    const auto p = glocal_test::randomProblem(seed, 1 + static_cast<int>(rng.below(8)),
                                              1 + static_cast<int>(rng.below(30)), 3, rng.chance(0.5), true);
    const Evaluator evaluator(p);
    const glocal::TravelTable table(p);
    const Genes genes = randomChromosome(p, rng);
    EXPECT_NEAR(evaluator.objective(genes), glocal::makespan(p, table, decode(p, genes)), 1e-9) << seed;
    EXPECT_EQ(encode(p, decode(p, genes)).size(), genes.size());
  }
}
