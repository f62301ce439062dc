// Precedence, depots, speeds and the weighted objective in both planning modes (docs/design.md §14):
// property tests over many seeds (every mutation followed by the repair, every enhanced plan keeps
// every pair and pin), hand-worked repairs, and the evaluator against glocal::score.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "glocal_core/precedence.h"
#include "glocal_core/rng.h"
#include "glocal_core/routes.h"
#include "glocal_core/travel_table.h"
#include "glocal_planner/chromosome.h"
#include "glocal_planner/enhanced_search.h"
#include "glocal_planner/evaluator.h"
#include "glocal_planner/genetic_planner.h"
#include "glocal_planner/mutations.h"
#include "glocal_planner/precedence_repair.h"
#include "test_helpers.h"

using namespace glocal_planner;

namespace {

glocal::PlanningProblem precedenceProblem(std::uint64_t seed, bool extensions) {
  glocal::Rng rng(seed);
  const int agents = 1 + static_cast<int>(rng.below(6));
  const int tasks = 2 + static_cast<int>(rng.below(30));
  auto p = glocal_test::randomProblem(seed, agents, tasks, 1 + static_cast<int>(rng.below(3)), rng.chance(0.5), rng.chance(0.5));
  glocal_test::addRandomPrecedence(p, seed, rng.chance(0.5));
  if (extensions) glocal_test::addRandomExtensions(p, seed, rng.chance(0.5));
  return p;
}

// Two agents that can do everything, three tasks; task 0 must come before task 1.
glocal::PlanningProblem handProblem() {
  glocal::PlanningProblem p;
  for (int a = 0; a < 2; ++a) {
    glocal::PlanningAgent agent;
    agent.mission_index = a;
    agent.capabilities = 1;
    agent.start = agent.home = {0.0, 10.0 * a};
    p.agents.push_back(agent);
  }
  for (int t = 0; t < 3; ++t) {
    glocal::PlanningTask task;
    task.mission_index = t;
    task.capability = 0;
    task.position = {5.0 * t, 1.0};
    p.tasks.push_back(task);
  }
  p.tasks[0].before = {1};
  return p;
}

}  // namespace

TEST(PrecedenceRepair, MovesALinkedTaskToTheAgentOfItsGroupsLastTask) {
  const auto p = handProblem();
  PrecedenceRepair repair(p);
  // genes: agent 0 does {1, 2}, agent 1 does {0}. Task 1 (the group's last) is on agent 0, so
  // task 0 moves there, just before task 1.
  Genes genes{3, 1, 2, 4, 0};
  Starts starts = agentGenePositions(p, genes);
  ASSERT_TRUE(repair.repair(genes, starts));
  EXPECT_EQ(genes, (Genes{3, 0, 1, 2, 4}));
  EXPECT_EQ(starts, (Starts{0, 4}));
}

TEST(PrecedenceRepair, SwapsAPairThatIsOutOfOrderInItsSlots) {
  const auto p = handProblem();
  PrecedenceRepair repair(p);
  Genes genes{3, 1, 2, 0};  // task 1 before task 0 on agent 0: they trade slots 1 and 3
  Starts starts = agentGenePositions(p, genes);
  ASSERT_TRUE(repair.repair(genes, starts));
  EXPECT_EQ(genes, (Genes{3, 0, 2, 1}));
}

TEST(PrecedenceRepair, FollowsThePinAndAddsTheAgentGeneWhenMissing) {
  auto p = handProblem();
  p.tasks[1].pinned_agent = 1;  // task 0 is agent 1's task in progress... here: bound to agent 1
  PrecedenceRepair repair(p);
  Genes genes{3, 0, 1, 2};  // agent 1 has no gene
  Starts starts = agentGenePositions(p, genes);
  ASSERT_TRUE(repair.repair(genes, starts));
  EXPECT_EQ(genes, (Genes{3, 2, 4, 0, 1}));
}

TEST(PrecedenceRepair, LeavesGenesThatKeepEveryPairAlone) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const auto p = precedenceProblem(seed, false);
    PrecedenceRepair repair(p);
    glocal::Rng rng(seed);
    Genes genes = randomChromosome(p, rng);
    Starts starts = agentGenePositions(p, genes);
    repair.repair(genes, starts);
    const Genes kept = genes;
    EXPECT_FALSE(repair.repair(genes, starts)) << seed;
    EXPECT_EQ(genes, kept) << seed;
  }
}

// Every mutation of the paper, followed by the repair, over many seeds: the child is a feasible
// chromosome with the same tasks, keeps every pair and pin, and its agent gene positions are right.
TEST(PrecedenceRepair, EveryMutationFollowedByTheRepairKeepsPrecedence) {
  int repaired = 0, pairs = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const auto p = precedenceProblem(seed, seed % 2 == 0);
    for (const auto& t : p.tasks) pairs += static_cast<int>(t.before.size());
    Mutator mutator(p);
    PrecedenceRepair repair(p);
    glocal::Rng rng(seed);
    Genes genes = randomChromosome(p, rng);
    Starts starts = agentGenePositions(p, genes);
    repair.repair(genes, starts);
    ASSERT_TRUE(glocal::brokenPrecedence(p, decode(p, genes)).empty()) << "random chromosome, seed " << seed;
    for (int step = 0; step < 40; ++step) {
      const Genes before = genes;
      if (!mutator.mutate(genes, starts, rng)) continue;
      repaired += repair.repair(genes, starts);
      ASSERT_TRUE(isFeasible(p, genes)) << "seed " << seed << " step " << step;
      ASSERT_EQ(glocal_test::sortedTasks(p, genes), glocal_test::sortedTasks(p, before));
      ASSERT_EQ(starts, agentGenePositions(p, genes)) << "seed " << seed << " step " << step;
      const auto broken = glocal::brokenPrecedence(p, decode(p, genes));
      ASSERT_TRUE(broken.empty()) << "seed " << seed << " step " << step << ": task " << broken.front().first << " before "
                                  << broken.front().second;
    }
  }
  EXPECT_GT(pairs, 300);
  EXPECT_GT(repaired, 1000) << "the mutations hardly ever break a pair: the test does not exercise the repair";
}

// The evaluator (fast tables, or the per-agent-speed path) against glocal::score, the reference:
// depots, weights and speeds, from scratch and incrementally after mutations.
TEST(Evaluator, ObjectiveWithDepotsWeightsAndSpeedsMatchesTheReference) {
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    auto p = precedenceProblem(seed, true);
    const Evaluator evaluator(p);
    const glocal::TravelTable table(p);
    Mutator mutator(p);
    glocal::Rng rng(seed);
    Genes genes = randomChromosome(p, rng);
    Starts starts = agentGenePositions(p, genes);
    std::vector<double> times(p.agents.size());
    double incremental = evaluator.timeRoutes(genes, starts, times.data());
    for (int step = 0; step < 20; ++step) {
      const double reference = glocal::score(p, table, decode(p, genes)).objective;
      ASSERT_NEAR(evaluator.objective(genes), reference, 1e-9 * reference) << seed;
      ASSERT_NEAR(incremental, reference, 1e-9 * reference) << "seed " << seed << " step " << step;
      if (!mutator.mutate(genes, starts, rng)) break;
      incremental = evaluator.retime(genes, starts, times.data(), mutator.lastChange());
    }
  }
}

namespace {
// Two agents, (0, 0) at 2 m/s and (0, 3) at v_max 10 m/s; depots at (6, 0) and (100, 100); sum
// weight 0.5; no task.
glocal::PlanningProblem twoAgentsTwoDepots() {
  glocal::PlanningProblem p;
  p.v_max = 10.0;
  p.depots = {{6.0, 0.0}, {100.0, 100.0}};
  p.sum_weight = 0.5;
  for (int a = 0; a < 2; ++a) {
    glocal::PlanningAgent agent;
    agent.mission_index = a;
    agent.capabilities = 1;
    agent.start = agent.home = {0.0, 3.0 * a};
    agent.speed = a == 0 ? 2.0 : 0.0;
    p.agents.push_back(agent);
  }
  return p;
}
}  // namespace

// A hand-worked objective: one agent at (0, 0) with speed 2 (v_max 10), one task at (6, 8) of 1 s,
// depots at (6, 0) and (100, 100); sum weight 0.5, and a second, idle agent at (0, 3) whose way to
// the nearest depot, (6, 0), is sqrt(45) m at v_max.
TEST(Evaluator, HandWorkedObjective) {
  glocal::PlanningProblem p = twoAgentsTwoDepots();
  glocal::PlanningTask task;
  task.capability = 0;
  task.position = {6.0, 8.0};
  task.duration_s = 1.0;
  p.tasks.push_back(task);
  // Agent 0: 10 m / 2 + 1 s + 8 m / 2 = 10 s. Agent 1: sqrt(45) / 10 s.
  const double idle = std::sqrt(45.0) / 10.0;
  const Evaluator evaluator(p);
  EXPECT_NEAR(evaluator.objective(Genes{1, 0}), 10.0 + 0.5 * (10.0 + idle), 1e-12);
}

// No task left (a re-plan after the last one was done): the plan is empty, but the agents still
// drive to their nearest depot, and the result reports what that costs. Agent 0 at (0, 0), speed
// 2 m/s: 6 m to (6, 0) = 3 s; agent 1 at (0, 3) at v_max 10 m/s: sqrt(45) / 10 s; sum weight 0.5.
TEST(GeneticPlanner, AnEmptyProblemReportsTheDriveToTheDepots) {
  const glocal::PlanningProblem p = twoAgentsTwoDepots();
  const double idle = std::sqrt(45.0) / 10.0;
  for (const char* mode : {"paper", "enhanced"}) {
    GaParams params;
    params.mode = mode;
    const PlanResult r = GeneticPlanner(params).plan(p);
    ASSERT_EQ(r.routes.size(), 2u) << mode;
    EXPECT_TRUE(r.routes[0].empty() && r.routes[1].empty()) << mode;
    EXPECT_NEAR(r.makespan_s, 3.0, 1e-12) << mode;
    EXPECT_NEAR(r.objective, 3.0 + 0.5 * (3.0 + idle), 1e-12) << mode;
    EXPECT_NEAR(r.best_initial_objective, r.objective, 1e-12) << mode;
  }
}

// Both modes: the plan keeps every pair and pin, and its reported objective is the reference's.
TEST(GeneticPlanner, BothModesKeepPrecedenceAndReportTheObjective) {
  for (const char* mode : {"paper", "enhanced"}) {
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      const auto p = precedenceProblem(seed, seed % 2 == 1);
      GaParams params;
      params.mode = mode;
      params.population = 30;
      params.generations = 60;
      params.seed = seed;
      const PlanResult r = GeneticPlanner(params).plan(p);
      ASSERT_TRUE(glocal::isFeasible(p, r.routes)) << mode << " seed " << seed;
      ASSERT_TRUE(glocal::brokenPrecedence(p, r.routes).empty()) << mode << " seed " << seed;
      const glocal::TravelTable table(p);
      const glocal::RouteScore s = glocal::score(p, table, r.routes);
      EXPECT_NEAR(r.objective, s.objective, 1e-9 * s.objective) << mode << " seed " << seed;
      EXPECT_NEAR(r.makespan_s, s.makespan_s, 1e-9 * s.makespan_s) << mode << " seed " << seed;
      EXPECT_LE(r.objective, r.best_initial_objective + 1e-9) << mode << " seed " << seed;
    }
  }
}

// Every state of the enhanced search, not only the plan it returns: the start and each of 40
// ruin-and-recreate moves (all taken, so the walk goes where acceptance would not), every fifth
// followed by the tail exchanges of exchangeTails, keep every
// task once, capabilities, pins and pairs, over 300 seeds; the state's times, makespan, sum and
// objective are its routes'.
TEST(EnhancedSearch, EveryMoveKeepsPrecedencePinsAndCapabilities) {
  int linked_moves = 0, exchanges = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const auto p = precedenceProblem(seed, seed % 2 == 0);
    const bool linked = p.hasPrecedence();
    glocal::Rng rng(seed);
    EnhancedSearch search(p, rng);
    const glocal::TravelTable table(p);
    EnhancedSearch::State state = search.initial();
    for (int step = 0; step <= 40; ++step) {
      if (step > 0) search.move(state);
      if (step % 5 == 4) exchanges += search.exchangeTails(state);
      ASSERT_TRUE(glocal::isFeasible(p, state.routes)) << "seed " << seed << " step " << step;
      const auto broken = glocal::brokenPrecedence(p, state.routes);
      ASSERT_TRUE(broken.empty()) << "seed " << seed << " step " << step << ": task " << broken.front().first << " before "
                                  << broken.front().second;
      EnhancedSearch::State fresh = state;
      search.refresh(fresh);
      ASSERT_EQ(fresh.times, state.times) << "seed " << seed << " step " << step;
      // The state's figures are its routes', as glocal::score computes them from scratch.
      const glocal::RouteScore ref = glocal::score(p, table, state.routes);
      for (const EnhancedSearch::State* st : {&state, &fresh}) {
        ASSERT_NEAR(st->makespan, ref.makespan_s, 1e-9 * (1 + ref.makespan_s)) << "seed " << seed << " step " << step;
        ASSERT_NEAR(st->total, ref.sum_s, 1e-9 * (1 + ref.sum_s)) << "seed " << seed << " step " << step;
        ASSERT_NEAR(st->objective, ref.objective, 1e-9 * (1 + ref.objective)) << "seed " << seed << " step " << step;
      }
      linked_moves += linked && step > 0;
    }
  }
  EXPECT_GT(linked_moves, 5000);
  EXPECT_GT(exchanges, 100);
}
