#include <gtest/gtest.h>

#include <cstdio>

#include "glocal_core/plan.h"
#include "glocal_core/rng.h"
#include "glocal_core/routes.h"
#include "glocal_core/travel_table.h"
#include "glocal_planner/chromosome.h"
#include "glocal_planner/evaluator.h"
#include "glocal_planner/genetic_planner.h"
#include "glocal_planner/mutations.h"
#include "test_helpers.h"

using namespace glocal_planner;

namespace {
GaParams smallParams(std::uint64_t seed) {
  GaParams params;
  params.population = 60;
  params.generations = 300;
  params.seed = seed;
  return params;
}
}  // namespace

TEST(GeneticPlanner, FeasibleAndNeverWorseThanBestInitial) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto p = glocal_test::randomProblem(seed, 5, 30, 3, seed % 2 == 0, seed % 3 == 0);
    const PlanResult r = GeneticPlanner(smallParams(seed)).plan(p);
    const glocal::TravelTable table(p);
    ASSERT_TRUE(glocal::isFeasible(p, r.routes)) << seed;
    EXPECT_NEAR(r.makespan_s, glocal::makespan(p, table, r.routes), 1e-9);
    EXPECT_LE(r.makespan_s, r.best_initial_objective);
    EXPECT_EQ(r.generations, 300);
  }
}

TEST(GeneticPlanner, BeatsRandomFeasiblePlans) {
  const auto p = glocal_test::randomProblem(42, 6, 60, 3, false);
  GaParams params = smallParams(3);
  params.population = 100;
  params.generations = 1500;
  const PlanResult r = GeneticPlanner(params).plan(p);
  // Compare with the median of many random feasible plans, and the best of them.
  const Evaluator evaluator(p);
  glocal::Rng rng(99);
  std::vector<double> random;
  for (int i = 0; i < 500; ++i) random.push_back(evaluator.objective(randomChromosome(p, rng)));
  std::sort(random.begin(), random.end());
  EXPECT_LT(r.makespan_s, random.front());
  EXPECT_LT(r.makespan_s, 0.8 * random[random.size() / 2]);
}

TEST(GeneticPlanner, SameSeedSamePlanOtherSeedOtherSearch) {
  const auto p = glocal_test::randomProblem(5, 4, 25, 2, true);
  const PlanResult a = GeneticPlanner(smallParams(11)).plan(p);
  const PlanResult b = GeneticPlanner(smallParams(11)).plan(p);
  EXPECT_EQ(a.routes, b.routes);
  EXPECT_EQ(a.makespan_s, b.makespan_s);
  const PlanResult c = GeneticPlanner(smallParams(12)).plan(p);
  EXPECT_NE(a.routes, c.routes);
}

TEST(GeneticPlanner, ReplanningUsesOnlyLiveAgentsAndPendingTasks) {
  glocal::Mission m;
  m.name = "replan";
  m.capabilities = {"c"};
  for (int a = 0; a < 4; ++a) m.agents.push_back({"a" + std::to_string(a), {10.0 * a, 0}, 1});
  for (int t = 0; t < 12; ++t) m.tasks.push_back({"t" + std::to_string(t), {5.0 * t, 20}, 0, 1.0});
  glocal::MissionProgress progress = glocal::startProgress(m);
  progress.agents[1].broken = true;
  progress.agents[2].task_in_progress = 4;
  for (int t : {0, 3, 7}) progress.completed[t] = true;
  const glocal::PlanningProblem p = glocal::replanningProblem(m, progress);
  const PlanResult r = GeneticPlanner(smallParams(1)).plan(p);
  const glocal::Plan plan = glocal::planFromRoutes(m, p, r.routes, {});
  EXPECT_TRUE(plan.assignments[1].empty());        // broken agent gets nothing
  ASSERT_FALSE(plan.assignments[2].empty());
  EXPECT_EQ(plan.assignments[2].front(), 4);       // task in progress kept with its owner, first
  std::vector<int> planned;
  for (const auto& tasks : plan.assignments) planned.insert(planned.end(), tasks.begin(), tasks.end());
  std::sort(planned.begin(), planned.end());
  EXPECT_EQ(planned, (std::vector<int>{1, 2, 4, 5, 6, 8, 9, 10, 11}));  // finished tasks left out
}

TEST(GeneticPlanner, TimeLimitStopsEarly) {
  const auto p = glocal_test::randomProblem(8, 10, 150, 4, false);
  GaParams params;
  params.generations = 1000000;
  params.time_limit_s = 0.2;
  const PlanResult r = GeneticPlanner(params).plan(p);
  EXPECT_LT(r.generations, 1000000);
  EXPECT_TRUE(glocal::isFeasible(p, r.routes));
}

TEST(GeneticPlanner, NoTasksGivesEmptyRoutes) {
  auto p = glocal_test::randomProblem(2, 3, 1, 1, false);
  p.tasks.clear();
  const PlanResult r = GeneticPlanner(smallParams(1)).plan(p);
  ASSERT_EQ(r.routes.size(), 3u);
  for (const auto& route : r.routes) EXPECT_TRUE(route.empty());
}

TEST(EnhancedMode, PlansStayFeasible) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const auto p = glocal_test::randomProblem(seed, 1 + seed % 7, 5 + seed % 40, 1 + seed % 4, seed % 2 == 0, seed % 3 == 0);
    GaParams params = smallParams(seed);
    params.mode = "enhanced";
    params.generations = 30;  // 300 iterations
    const PlanResult r = GeneticPlanner(params).plan(p);
    const glocal::TravelTable table(p);
    ASSERT_TRUE(glocal::isFeasible(p, r.routes)) << seed;
    EXPECT_NEAR(r.makespan_s, glocal::makespan(p, table, r.routes), 1e-9);
    EXPECT_LE(r.makespan_s, r.best_initial_objective + 1e-9);
  }
}

TEST(EnhancedMode, BeatsPaperModeAtAFixedBudget) {
  // A fixed, deterministic budget: the paper GA at its full 500 x 5000 against 2000 iterations of
  // the enhanced search (which take less time than the GA here).
  const auto p = glocal_test::randomProblem(77, 6, 80, 3, false);
  GaParams paper;
  paper.seed = 4;
  GaParams enhanced = paper;
  enhanced.mode = "enhanced";
  enhanced.generations = 200;
  const PlanResult a = GeneticPlanner(paper).plan(p);
  const PlanResult b = GeneticPlanner(enhanced).plan(p);
  EXPECT_LT(b.makespan_s, 0.95 * a.makespan_s) << "paper " << a.makespan_s << " enhanced " << b.makespan_s;
  EXPECT_TRUE(glocal::isFeasible(p, b.routes));
}

TEST(EnhancedMode, SameSeedSamePlanWithoutTimeLimit) {
  const auto p = glocal_test::randomProblem(9, 5, 40, 2, true);
  GaParams params = smallParams(6);
  params.mode = "enhanced";
  params.generations = 50;
  EXPECT_EQ(GeneticPlanner(params).plan(p).routes, GeneticPlanner(params).plan(p).routes);
}

TEST(GeneticPlanner, ElitismNeverLosesTheBestPlan) {
  // The same seed replays the same generations, so a run of g + 1 generations extends the run of
  // g: with at least one elite kept unchanged, its best makespan can only stay or improve.
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto p = glocal_test::randomProblem(seed + 50, 4, 20, 2, false);
    GaParams params = smallParams(seed);
    params.population = 20;
    params.mutation_probability = 0.9;  // many mutants, so a lost best would show quickly
    double previous = 1e300;
    for (int g = 0; g <= 40; ++g) {
      params.generations = g;
      const double makespan = GeneticPlanner(params).plan(p).makespan_s;
      ASSERT_LE(makespan, previous) << "seed " << seed << ", generation " << g;
      previous = makespan;
    }
  }
}

TEST(EnhancedMode, FixedIterationPlansMatchTheSearchRecordedBefore) {
  // The search's decisions at a fixed number of iterations, recorded with commit 6a67ae33 (before
  // the insertion priced each slot once and the hot look-ups were inlined): a speed-up must leave
  // every plan as it was. Routes of 50-75 tasks, so that insertion looks next to the nearest
  // tasks rather than along whole routes; with precedence, depots, weights and speeds too. The
  // objective is the longest route's time; the sum of every route's time and the tasks' order
  // (a polynomial hash of the routes) catch a change in the other routes. Recorded on x86-64
  // (SSE2, no FMA contraction): a target that fuses multiply-adds computes other times.
  struct Case {
    std::uint64_t seed;
    int agents, tasks, capabilities;
    bool closed, mid_mission, precedence, extensions;
    double objective, total;  // recorded, %.17g
    std::uint64_t order;      // recorded
  };
  const Case cases[] = {
      {11, 3, 150, 1, true, false, false, false, 380.41460861025598, 1138.557899155099, 12540163576242021509u},
      {12, 2, 150, 2, false, true, false, false, 579.49364619746132, 1106.8294128548396, 15916062260303146929u},
      {13, 3, 160, 2, true, false, true, false, 576.82059677036466, 1302.5754726718028, 5286554780275515908u},
      {14, 3, 150, 2, false, false, false, true, 468.1930303412239, 1080.0588751281955, 16954275813600195707u},
  };
  for (const Case& c : cases) {
    auto p = glocal_test::randomProblem(c.seed, c.agents, c.tasks, c.capabilities, c.closed, c.mid_mission);
    if (c.precedence) glocal_test::addRandomPrecedence(p, c.seed, true);
    if (c.extensions) glocal_test::addRandomExtensions(p, c.seed, true);
    GaParams params = smallParams(c.seed);
    params.mode = "enhanced";
    params.generations = 300;  // 3000 iterations
    const PlanResult r = GeneticPlanner(params).plan(p);
    const double total = glocal::score(p, glocal::TravelTable(p), r.routes).sum_s;
    std::uint64_t order = 0;
    for (const auto& route : r.routes) {
      for (int t : route) order = order * 1000003u + static_cast<std::uint64_t>(t + 1);
      order = order * 1000003u;  // the end of a route
    }
    char got[128];
    std::snprintf(got, sizeof got, "%.17g, %.17g, %llu", r.objective, total, static_cast<unsigned long long>(order));
    EXPECT_EQ(r.objective, c.objective) << "seed " << c.seed << ": got " << got;
    EXPECT_EQ(total, c.total) << "seed " << c.seed << ": got " << got;
    EXPECT_EQ(order, c.order) << "seed " << c.seed << ": got " << got;
  }
}
