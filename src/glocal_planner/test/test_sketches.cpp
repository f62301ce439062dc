// Agent shrink children kept as sketches (gene_pool.h): the bound never exceeds the child's
// objective, a sketch written later is the child the plain shrink writes, and the GA gives the
// plain GA's plans to the last bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "glocal_core/grid_travel.h"
#include "glocal_core/mission_io.h"
#include "glocal_core/planning_problem.h"
#include "glocal_core/rng.h"
#include "glocal_planner/chromosome.h"
#include "glocal_planner/evaluator.h"
#include "glocal_planner/genetic_planner.h"
#include "glocal_planner/mutations.h"
#include "test_helpers.h"

using namespace glocal_planner;

namespace {
glocal::PlanningTask task(double x, double y, double duration) {
  glocal::PlanningTask t;
  t.mission_index = 0;
  t.position = {x, y};
  t.capability = 0;
  t.duration_s = duration;
  return t;
}

glocal::PlanningAgent agentAt(double x, double y) {
  glocal::PlanningAgent a;
  a.start = a.home = {x, y};
  a.capabilities = 1;
  return a;
}
}  // namespace

TEST(ShrinkBound, HandComputedTwoAgentsOnALine) {
  // v_max 1, open tours, one capability. Agent 0 at (0, 0) does task 0 (10, 0; 2 s) then task 1
  // (20, 0; 3 s): 10 + 2 + 10 + 3 = 25 s. Agent 1 at (0, 5) does task 2 (15, 5; 4 s): 15 + 4 = 19 s.
  // Shrinking agent 1 puts task 2 into agent 0's route: the route grows by at least the task's
  // 4 s wherever it goes (a detour is never negative on a plane), so the bound is 25 + 4 = 29 s;
  // the child is one of [2 0 1] sqrt(250) + 4 + sqrt(50) + 2 + 10 + 3, [0 2 1] 10 + 2 + sqrt(50)
  // + 4 + sqrt(50) + 3 and [0 1 2] 25 + sqrt(50) + 4. Shrinking agent 0 gives agent 1 its two
  // tasks: bound 19 + 2 + 3 = 24 s.
  glocal::PlanningProblem p;
  p.v_max = 1.0;
  p.agents = {agentAt(0, 0), agentAt(0, 5)};
  p.tasks = {task(10, 0, 2), task(20, 0, 3), task(15, 5, 4)};
  for (int t = 0; t < 3; ++t) p.tasks[t].mission_index = t;
  const Evaluator evaluator(p);
  ASSERT_TRUE(evaluator.canBound());
  Mutator mutator(p);
  const GeneCodec codec(3);
  const Genes parent = {codec.geneOf(0), 0, 1, codec.geneOf(1), 2};
  const Starts starts = agentGenePositions(p, parent);
  std::vector<double> times(2);
  ASSERT_DOUBLE_EQ(evaluator.timeRoutes(parent, starts, times.data()), 25.0);
  ASSERT_DOUBLE_EQ(times[1], 19.0);
  const double r50 = std::sqrt(50.0), r250 = std::sqrt(250.0);
  const double into_agent_0[3] = {r250 + 4 + r50 + 2 + 10 + 3, 10 + 2 + r50 + 4 + r50 + 3, 25 + r50 + 4};
  int victims[2] = {0, 0};
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    glocal::Rng rng(seed);
    Genes child;
    Starts child_starts;
    if (!mutator.mutate(parent, starts, child, child_starts, rng, true) || !mutator.sketched()) continue;
    const double bound = evaluator.shrinkBound(mutator.sketch(), parent, starts, times.data());
    mutator.build(mutator.sketch(), parent, starts, child, child_starts);
    const double objective = evaluator.objective(child);
    ASSERT_LE(bound, objective) << seed;
    if (child[0] == codec.geneOf(0)) {
      ++victims[1];
      EXPECT_NEAR(bound, 29.0, 1e-6) << seed;
      const double* end = into_agent_0 + 3;
      EXPECT_NE(std::find_if(into_agent_0, end, [&](double x) { return std::fabs(x - objective) < 1e-9; }), end)
          << objective;
    } else {
      ++victims[0];
      EXPECT_NEAR(bound, 24.0, 1e-6) << seed;
      EXPECT_GT(objective, 24.0);
    }
  }
  EXPECT_GT(victims[0], 10);
  EXPECT_GT(victims[1], 10);
}

TEST(ShrinkBound, NeverAboveTheChildAndTheSketchIsThePlainShrinksChild) {
  int sketches = 0, above_parent = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    glocal::Rng shape(seed);
    const int agents = 2 + static_cast<int>(shape.below(10));
    const int tasks = 1 + static_cast<int>(shape.below(60));
    const auto p = glocal_test::randomProblem(seed, agents, tasks, 1 + static_cast<int>(shape.below(4)),
                                              shape.chance(0.5), shape.chance(0.5));
    const Evaluator evaluator(p);
    ASSERT_TRUE(evaluator.canBound()) << seed;
    Mutator sketching(p), plain(p);
    glocal::Rng start(seed * 31);
    const Genes parent = randomChromosome(p, start);
    const Starts starts = agentGenePositions(p, parent);
    std::vector<double> times(p.agents.size());
    const double parent_objective = evaluator.timeRoutes(parent, starts, times.data());
    for (int k = 0; k < 20; ++k) {
      glocal::Rng a(seed * 1000 + k), b(seed * 1000 + k);
      Genes sketched_child, plain_child;
      Starts sketched_starts, plain_starts;
      const bool done = sketching.mutate(parent, starts, sketched_child, sketched_starts, a, true);
      ASSERT_EQ(done, plain.mutate(parent, starts, plain_child, plain_starts, b)) << seed;
      ASSERT_EQ(a.next(), b.next()) << "the same draws, sketch or not; seed " << seed;
      if (!done || !sketching.sketched()) continue;
      ++sketches;
      const double bound = evaluator.shrinkBound(sketching.sketch(), parent, starts, times.data());
      sketching.build(sketching.sketch(), parent, starts, sketched_child, sketched_starts);
      ASSERT_EQ(sketched_child, plain_child) << seed;
      ASSERT_EQ(sketched_starts, plain_starts) << seed;
      const double objective = evaluator.objective(plain_child);
      ASSERT_LE(bound, objective) << "seed " << seed << " step " << k;
      above_parent += bound > parent_objective;
    }
  }
  EXPECT_GT(sketches, 1000);
  // The bound sees most children's loss: it is above the parent's objective for many of them.
  EXPECT_GT(above_parent, sketches / 4);
}

TEST(ShrinkBound, HoldsWhereDetoursVanish) {
  // Tasks without duration on one line, agents on it too: inserting a task between two others
  // on the line costs nothing in real numbers, and the float travel times can undercut the
  // parent's by an ulp. The margin must cover that: the bound stays at or below every child.
  int sketches = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    glocal::Rng rng(seed);
    glocal::PlanningProblem p;
    p.v_max = 0.1 + rng.uniform() * 3.0;
    p.return_to_start = seed % 2 == 0;
    auto onLine = [&] {
      const double s = rng.uniform(-1e3, 1e3);
      return glocal::Vec2{0.3 * s + 7.1, -1.7 * s + 0.9};
    };
    for (int a = 0; a < 2 + static_cast<int>(seed % 5); ++a) {
      glocal::PlanningAgent agent;
      agent.start = agent.home = onLine();
      agent.capabilities = 1;
      p.agents.push_back(agent);
    }
    for (int t = 0; t < 30; ++t) {
      glocal::PlanningTask task;
      task.mission_index = t;
      task.position = onLine();
      task.capability = 0;
      task.duration_s = 0.0;
      p.tasks.push_back(task);
    }
    const Evaluator evaluator(p);
    Mutator mutator(p);
    for (int k = 0; k < 40; ++k) {
      const Genes parent = randomChromosome(p, rng);
      const Starts starts = agentGenePositions(p, parent);
      std::vector<double> times(p.agents.size());
      evaluator.timeRoutes(parent, starts, times.data());
      Genes child;
      Starts child_starts;
      if (!mutator.mutate(parent, starts, child, child_starts, rng, true) || !mutator.sketched()) continue;
      ++sketches;
      const double bound = evaluator.shrinkBound(mutator.sketch(), parent, starts, times.data());
      mutator.build(mutator.sketch(), parent, starts, child, child_starts);
      ASSERT_LE(bound, evaluator.objective(child)) << "seed " << seed << " step " << k;
    }
  }
  EXPECT_GT(sketches, 500);
}

TEST(GeneticPlanner, SketchedChildrenGiveThePlainGAsPlans) {
  // Open and closed tours, agents mid-mission, and problems the bound does not serve (precedence,
  // depots and speeds: sketching is off there, so these check the switch).
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    glocal::Rng shape(seed);
    auto p = glocal_test::randomProblem(seed + 500, 2 + static_cast<int>(shape.below(9)),
                                        5 + static_cast<int>(shape.below(50)), 1 + static_cast<int>(shape.below(4)),
                                        seed % 2 == 0, seed % 3 == 0);
    if (seed % 10 == 7) glocal_test::addRandomPrecedence(p, seed, true);
    if (seed % 10 == 9) glocal_test::addRandomExtensions(p, seed, true);
    GaParams params;
    params.population = 60;
    params.generations = 150;
    params.mutation_probability = 0.5;                        // many shrinks, some of whose children win
    params.tournament_size = 1 + static_cast<int>(seed % 3);  // with 1, a winner may be a sketch
    params.seed = seed;
    const PlanResult sketched = GeneticPlanner(params, true).plan(p);
    const PlanResult plain = GeneticPlanner(params, false).plan(p);
    ASSERT_EQ(sketched.routes, plain.routes) << seed;
    ASSERT_EQ(sketched.objective, plain.objective) << seed;
    ASSERT_EQ(sketched.best_initial_objective, plain.best_initial_objective) << seed;
    ++compared;
  }
  EXPECT_EQ(compared, 40);
}

// On a grid map the travel table is the map's path lengths, a graph metric between cell centres,
// and an agent stopped part-way along a move starts a route only: the bound still holds, so the
// sketched GA plans exactly what the plain one does (the warehouse mission, at the start and with
// every agent half-way to its right-hand neighbour).
TEST(GeneticPlanner, OnAMapSketchedChildrenGiveThePlainGAsPlans) {
  const glocal::Mission mission = glocal::loadMission(std::string(GLOCAL_CONFIG_DIR) + "/missions/warehouse.yaml");
  ASSERT_TRUE(mission.map);
  glocal::MissionProgress progress = glocal::startProgress(mission);
  for (auto& agent : progress.agents) {
    const glocal::Vec2 right{agent.position.x + mission.map->map().resolution, agent.position.y};
    if (mission.map->onFreeCell(right)) agent.position.x = (agent.position.x + right.x) / 2.0;
  }
  for (const glocal::PlanningProblem& p :
       {glocal::initialProblem(mission), glocal::replanningProblem(mission, progress)}) {
    ASSERT_TRUE(Evaluator(p).canBound());
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      GaParams params;
      params.population = 60;
      params.generations = 200;
      params.mutation_probability = 0.5;
      params.seed = seed;
      const PlanResult sketched = GeneticPlanner(params, true).plan(p);
      const PlanResult plain = GeneticPlanner(params, false).plan(p);
      ASSERT_EQ(sketched.routes, plain.routes) << seed;
      ASSERT_EQ(sketched.objective, plain.objective) << seed;
    }
  }
}

TEST(Rng, Below53IsChance) {
  for (double p : {0.0, 1e-12, 0.1, 0.25, 1.0 / 3.0, 0.5, 0.9, 1.0 - 1e-16, 1.0}) {
    glocal::Rng a(7), b(7);
    const std::uint64_t threshold = glocal::Rng::threshold53(p);
    for (int i = 0; i < 20000; ++i) ASSERT_EQ(a.chance(p), b.below53(threshold)) << p << " draw " << i;
  }
  // At the edge (random draws almost never land there): u < p * 2^53 holds for u = T - 1 and
  // fails for u = T, where T = threshold53(p); exact where p * 2^53 is a whole number.
  EXPECT_EQ(glocal::Rng::threshold53(0.5), std::uint64_t{1} << 52);
  EXPECT_EQ(glocal::Rng::threshold53(1.0), std::uint64_t{1} << 53);
  EXPECT_EQ(glocal::Rng::threshold53(0.0), 0u);
  for (double p : {0.1, 1.0 / 3.0, 0.9}) {
    const std::uint64_t t = glocal::Rng::threshold53(p);
    EXPECT_LT(static_cast<double>(t - 1) * 0x1.0p-53, p) << p;
    EXPECT_GE(static_cast<double>(t) * 0x1.0p-53, p) << p;
  }
}
