// The lookahead strategy (config/agent.yaml replan_strategy lookahead): the survivors run the
// planner's GA on the state a failure leaves and compare its plan with the local forecast.
// Oracles worked out by hand in the comments (the GA finds these optima of 3-4 tasks).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "glocal_agent/planner_lookahead.h"
#include "glocal_agent/repair_strategy.h"
#include "glocal_core/planning_problem.h"
#include "glocal_planner/mission_planner.h"
#include "test_worlds.h"

using namespace glocal_agent;

namespace {
// The research line (test_worlds.h): a0 (c) at 0, a1 (c) at 1000, a2 (c, d) at 500; t0-t2 (c) at
// 100, 600, 900, t3 (d) at (500, 100); 10 m/s, no work on site.
glocal::Mission lookaheadMission() { return glocal_test::researchLine("lookahead"); }

glocal_planner::GaParams ga() {
  glocal_planner::GaParams p;  // the paper's: population 500, 5000 generations
  p.generations = 500;         // plenty for 4 tasks
  return p;
}

WorldView world(const glocal::Mission& m, std::vector<std::vector<int>> allocated) {
  return glocal_test::allocatedWorld(m, std::move(allocated));
}

// The strategy tests' failure: a2 breaks holding t1, t2 (t3 done); a1 (w = -1) is unwilling, so
// a0 wins both: [t0, t1, t2] = 900 m = 90 s locally. Current: a2's 100 + 300 m = 40 s; the even
// spread: 40 x 3 / 2 = 60 s. The lookahead's plan: 40 s (a0 t0; a1 t2, t1).
WorldView unwillingWorld(const glocal::Mission& m) {
  auto w = world(m, {{0}, {}, {1, 2}});
  w.completed[3] = true;
  return w;
}
const std::vector<double> kUnwillingA1{0, -1, 0};

// Approach adaptive under `strategy`, a re-plan of 20 ticks x 2 s = 40 s, planner factor 1.
glocal::RunConfig adaptive(glocal::ReplanStrategy strategy) {
  glocal::RunConfig c;
  c.approach = glocal::Approach::Adaptive;
  c.tick_s = 2.0;
  c.replan_ticks = 20;
  c.strategy_planner_factor = 1.0;
  c.replan_strategy = strategy;
  return c;
}

RepairDecision decideFailureOfA2(const RepairStrategy& strategy, const glocal::Mission& m, const WorldView& w,
                                 const PlannerLookahead* lookahead) {
  return decideRepair(&strategy, m, w, {1, 2}, 2, -1, kUnwillingA1, glocal::WonTaskInsertion::Cheapest, false,
                      lookahead);
}
}  // namespace

TEST(PlannerLookahead, TheGasPlanOfTheStateAFullFailureLeaves) {
  const auto m = lookaheadMission();
  auto w = world(m, {{0}, {}, {1, 2}});
  w.completed[3] = true;
  // a2 breaks; t0, t1, t2 left for a0 (at 0) and a1 (at 1000). a0: t0 (100 m), a1: t2, t1
  // (100 + 300 m) -> 40 s. Any other split is longer: a0 t0, t1 = 600 m; a1 t1, t2 = 700 m.
  const PlannerLookahead lookahead(ga(), 1.0);
  EXPECT_NEAR(lookahead.makespanAfter(m, w, 2, -1), 40.0, 1e-9);
  // The same question twice (the memo) and from another lookahead (the seed): the same answer.
  EXPECT_EQ(lookahead.makespanAfter(m, w, 2, -1), PlannerLookahead(ga(), 1.0).makespanAfter(m, w, 2, -1));
}

TEST(PlannerLookahead, APartialFailureKeepsTheVictimForWhatItCanStillDo) {
  const auto m = lookaheadMission();
  const auto w = world(m, {{0}, {}, {1, 3}});
  // a2 loses c and keeps d: t3 is its (100 m), t0 a0's (100 m), t2 then t1 a1's (400 m) -> 40 s.
  EXPECT_NEAR(PlannerLookahead(ga(), 1.0).makespanAfter(m, w, 2, 0), 40.0, 1e-9);
  // Nobody changed (a task blocked for a robot; the planner is not told of it): a2 takes t3 and
  // t1 (100 + sqrt(100^2 + 100^2) m), a0 t0, a1 t2 -> 24.142 s.
  EXPECT_NEAR(PlannerLookahead(ga(), 1.0).makespanAfter(m, w, -1, -1), (100.0 + std::hypot(100.0, 100.0)) / 10.0, 1e-9);
}

TEST(PlannerLookahead, ATaskNobodyLiveCanDoIsInfinite) {
  const auto m = lookaheadMission();
  const auto w = world(m, {{0}, {}, {1, 3}});
  EXPECT_TRUE(std::isinf(PlannerLookahead(ga(), 1.0).makespanAfter(m, w, 2, -1))) << "a2, the only d, broke";
  EXPECT_TRUE(std::isinf(PlannerLookahead(ga(), 1.0).makespanAfter(m, w, 2, 1))) << "a2 lost d";
}

TEST(PlannerLookahead, WithThePlannersSeedItPredictsThePlannersPlan) {
  // 12 tasks on a ring, 3 agents: the GA's plan depends on its seed. Under LookaheadSeed::Planner
  // the prediction is the plan the planner makes for the same state and plan id (its routes
  // timed here independently: straight legs at 10 m/s, 1 s of work each).
  glocal::Mission m;
  m.name = "ring";
  m.v_max = 10.0;
  m.capabilities = {"c"};
  m.agents = {{"a0", {0, 0}, 1}, {"a1", {50, 0}, 1}, {"a2", {0, 50}, 1}, {"a3", {50, 50}, 1}};
  for (int k = 0; k < 12; ++k) {
    m.tasks.push_back({"t" + std::to_string(k), {100 * std::cos(k * 0.5236), 100 * std::sin(k * 0.5236)}, 0, 1.0});
  }
  const WorldView w = glocal_test::startWorld(m);
  glocal_planner::GaParams p = ga();
  p.generations = 30;  // short: far from the optimum, so the seed shows
  glocal::MissionProgress progress = glocal::startProgress(m);
  progress.agents[3].broken = true;
  const glocal::Plan plan = glocal_planner::planMission(m, glocal::replanningProblem(m, progress), p, 7);
  double longest = 0.0;
  for (std::size_t a = 0; a < 3; ++a) {
    glocal::Vec2 at = m.agents[a].position;
    double t = 0.0;
    for (int task : plan.assignments[a]) {
      t += std::hypot(m.tasks[task].position.x - at.x, m.tasks[task].position.y - at.y) / 10.0 + 1.0;
      at = m.tasks[task].position;
    }
    longest = std::max(longest, t);
  }
  EXPECT_NEAR(PlannerLookahead(p, 1.0, glocal::LookaheadSeed::Planner).makespanAfter(m, w, 3, -1, 7), longest, 1e-9);
  const PlannerLookahead lookahead(p, 1.0, glocal::LookaheadSeed::Planner);
  EXPECT_NEAR(lookahead.makespanAfter(m, w, 3, -1, 7), longest, 1e-9);
  EXPECT_NE(lookahead.makespanAfter(m, w, 3, -1, 8), longest) << "another plan id, another draw (not the memo's)";
}

TEST(PlannerLookahead, ItsBudgetAndWhatItRefuses) {
  EXPECT_EQ(PlannerLookahead(ga(), 0.1).params().generations, 50);
  EXPECT_EQ(PlannerLookahead(ga(), 0.0001).params().generations, 1);
  EXPECT_EQ(PlannerLookahead(ga(), 1.0).params().population, 500);
  glocal_planner::GaParams timed = ga();
  timed.time_limit_s = 1.0;
  EXPECT_THROW(PlannerLookahead(timed, 1.0), std::invalid_argument);
  EXPECT_THROW(PlannerLookahead(ga(), 0.0), std::invalid_argument);
  EXPECT_THROW(PlannerLookahead(ga(), 1.5), std::invalid_argument);
}

TEST(LookaheadStrategy, DecidesOnThePredictedPlanWhereTheEvenSpreadMisleads) {
  const auto m = lookaheadMission();
  const auto w = unwillingWorld(m);
  // Lookahead 40 + 40 < 90 -> planner; latency 60 + 40 is not < 90 -> local. At 25 ticks (50 s):
  // 40 + 50 is not < 90 -> local.
  const PlannerLookahead lookahead(ga(), 1.0);
  glocal::RunConfig c = adaptive(glocal::ReplanStrategy::Lookahead);
  EXPECT_EQ(decideFailureOfA2(*makeRepairStrategy(c), m, w, &lookahead), RepairDecision::Planner);
  EXPECT_THROW(decideFailureOfA2(*makeRepairStrategy(c), m, w, nullptr), std::logic_error);
  EXPECT_EQ(decideFailureOfA2(*makeRepairStrategy(adaptive(glocal::ReplanStrategy::Latency)), m, w, nullptr),
            RepairDecision::Local);
  c.replan_ticks = 25;
  EXPECT_EQ(decideFailureOfA2(*makeRepairStrategy(c), m, w, &lookahead), RepairDecision::Local);
}

TEST(LookaheadLastStrategy, TheLatencyRuleWhileFailuresAreToComeTheLookaheadAtTheLast) {
  const auto m = lookaheadMission();
  auto w = unwillingWorld(m);
  // Latency says local, lookahead planner (above). Told of 2 failures: a2's is the first
  // (failures so far 1) -> latency.
  const PlannerLookahead lookahead(ga(), 1.0);
  glocal::RunConfig c = adaptive(glocal::ReplanStrategy::LookaheadLast);
  c.failures = 2;
  const auto strategy = makeRepairStrategy(c);
  EXPECT_EQ(forecastRepair(m, w, {1, 2}, 2, -1, kUnwillingA1).failures_so_far, 1);
  EXPECT_EQ(decideFailureOfA2(*strategy, m, w, &lookahead), RepairDecision::Local);
  // a0 lost d (which it never had: nothing else changes) in an earlier partial failure: a2's is
  // the second and last -> the lookahead's rule.
  w.lost[0] = 0b10;
  EXPECT_EQ(forecastRepair(m, w, {1, 2}, 2, -1, kUnwillingA1).failures_so_far, 2);
  EXPECT_EQ(decideFailureOfA2(*strategy, m, w, &lookahead), RepairDecision::Planner);
  w.broken[1] = true;  // and a1 broke before: 3 so far, still at or past the last
  EXPECT_EQ(forecastRepair(m, w, {1, 2}, 2, -1, kUnwillingA1).failures_so_far, 3);
}
