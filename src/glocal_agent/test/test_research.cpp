// The agents' side of the research extensions (docs/design.md §11): a partial failure of this
// agent, the forecast of a local round and the repair strategies deciding on it, and the seeded
// model of the first-replies race. Oracles worked out by hand in the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "glocal_agent/agent_core.h"
#include "glocal_agent/repair_forecast.h"
#include "glocal_agent/repair_strategy.h"
#include "glocal_agent/seeded_replies.h"
#include "test_worlds.h"

using namespace glocal_agent;

namespace {
// The research line (test_worlds.h): a0 (c) at 0, a1 (c) at 1000, a2 (c, d) at 500; t0-t2 (c) at
// 100, 600, 900, t3 (d) at (500, 100); 10 m/s, no work on site.
glocal::Mission researchMission() { return glocal_test::researchLine("research"); }

WorldView world(const glocal::Mission& m, std::vector<std::vector<int>> allocated) {
  return glocal_test::allocatedWorld(m, std::move(allocated));
}
}  // namespace

TEST(PartialFailure, TheAgentDropsTheTasksItCanNoLongerDoAndKeepsTheRest) {
  const auto m = researchMission();
  AgentCore core(m, 2, 1.0, {});
  core.offerPlan(PlanView{0, 0, 0, {1, 3}});
  ASSERT_EQ(core.tick(0), AgentCore::TickStatus::Done);  // 10 m/tick: still on the way to t1
  core.observeWorld(world(m, {{0}, {}, {1, 3}}));
  const std::vector<int> lost_tasks{1};
  EXPECT_EQ(core.onFailure(2, &lost_tasks, 0), std::vector<int>{1}) << "it negotiates them like everyone else";
  EXPECT_FALSE(core.broken());
  EXPECT_EQ(std::vector<int>(core.executor().route().begin(), core.executor().route().end()), std::vector<int>{3});
  EXPECT_EQ(core.capabilities(), glocal::CapabilityMask{0b10});
  EXPECT_EQ(core.replyTo(1).willingness, -1.0) << "without c it is unwilling for a c task";
  EXPECT_EQ(core.replyTo(3).willingness, 0.0);
}

TEST(PartialFailure, AnAgentNeverToldOfItsLossLearnsItFromTheWorldState) {
  const auto m = researchMission();
  AgentCore core(m, 2, 1.0, {});
  core.offerPlan(PlanView{0, 0, 0, {1, 3}});
  ASSERT_EQ(core.tick(0), AgentCore::TickStatus::Done);
  auto w = world(m, {{0}, {}, {1, 3}});
  w.lost[2] = 0b01;  // the environment says a2 lost c; its notice never arrived
  core.observeWorld(w);
  EXPECT_EQ(core.capabilities(), glocal::CapabilityMask{0b10});
  EXPECT_EQ(std::vector<int>(core.executor().route().begin(), core.executor().route().end()), std::vector<int>{3});
  EXPECT_FALSE(core.broken());
}

TEST(PartialFailure, AnAllocationRoundNegotiatesTheNamedTasksNotDoneYet) {
  const auto m = researchMission();
  AgentCore core(m, 0, 1.0, {});
  auto w = world(m, {{}, {}, {}});
  w.completed[2] = true;
  core.observeWorld(w);
  const std::vector<int> all{0, 1, 2, 3};
  EXPECT_EQ(core.onFailure(-1, &all), (std::vector<int>{0, 1, 3}));
  EXPECT_FALSE(core.broken());
}

TEST(RepairForecast, FullFailureRoundWinnersRoutesAndEstimates) {
  const auto m = researchMission();
  // a2 fails with t1, t2 pending. t1 (600): a0 u = 1/min(600, 500 to t0) = 1/500, a1 u = 1/400
  // -> a1. t2 (900): a0 1/800, a1 1/100 -> a1. a1 inserts t1 (route [t1], 400 m), then t2:
  // before t1 costs 100 + 300 - 400 = 0, after it 300 -> [t2, t1] = 400 m = 40 s. a0: 10 s.
  // Current: a2's 100 + 300 m = 40 s. Planner estimate: 40 x 3 live / 2 live = 60 s.
  const RepairForecast f = forecastRepair(m, world(m, {{0}, {}, {1, 2}}), {1, 2}, 2, -1, {0, 0, 0});
  EXPECT_DOUBLE_EQ(f.current_s, 40.0);
  EXPECT_DOUBLE_EQ(f.local_s, 40.0);
  EXPECT_DOUBLE_EQ(f.planner_s, 60.0);
  EXPECT_EQ(f.tasks, 2u);
}

TEST(RepairForecast, PartialFailureTheVictimStaysWithWhatItCanStillDo) {
  const auto m = researchMission();
  // a2 (c, d) holds t1, t3 and loses c: t1 to repair. t1: a0 1/500, a1 1/400, a2 unwilling -> a1,
  // 400 m = 40 s. a2 keeps t3: 100 m = 10 s. Current: a2's 100 + sqrt(100^2 + 100^2) m = 24.142 s.
  // A partial failure loses no agent: planner estimate = current.
  const RepairForecast f = forecastRepair(m, world(m, {{0}, {}, {1, 3}}), {1}, 2, 0, {0, 0, 0});
  const double current = (100.0 + std::hypot(100.0, 100.0)) / 10.0;
  EXPECT_NEAR(f.current_s, current, 1e-9);
  EXPECT_DOUBLE_EQ(f.local_s, 40.0);
  EXPECT_NEAR(f.planner_s, current, 1e-9);
}

TEST(RepairForecast, ATaskNobodyWouldTakeMakesTheLocalRoundHopeless) {
  const auto m = researchMission();
  // a2 (the only d agent) fails with t3 pending: nobody left is willing.
  const RepairForecast f = forecastRepair(m, world(m, {{0}, {}, {3}}), {3}, 2, -1, {0, 0, 0});
  EXPECT_TRUE(std::isinf(f.local_s));
  // Unwilling by disposition: a1 at w = -1 is dropped, a0 wins t1 instead (a0's route: t0, t1).
  const RepairForecast g = forecastRepair(m, world(m, {{0}, {}, {1}}), {1}, 2, -1, {0, -1, 0});
  EXPECT_DOUBLE_EQ(g.local_s, 60.0);
}

TEST(RepairStrategy, EachRuleAtItsThreshold) {
  RepairForecast f;
  f.current_s = 100.0;
  f.local_s = 110.0;
  f.planner_s = 100.0;
  f.tasks = 4;
  EXPECT_EQ(PaperStrategy().decide(f), RepairDecision::Local);
  EXPECT_EQ(TaskCountStrategy(4).decide(f), RepairDecision::Local);
  EXPECT_EQ(TaskCountStrategy(3).decide(f), RepairDecision::Planner);
  EXPECT_EQ(MakespanStrategy(0.10).decide(f), RepairDecision::Local);   // 110 <= 1.10 x 100
  EXPECT_EQ(MakespanStrategy(0.09).decide(f), RepairDecision::Planner);
  EXPECT_EQ(LatencyStrategy(10.0).decide(f), RepairDecision::Local);    // 100 + 10 is not < 110
  EXPECT_EQ(LatencyStrategy(9.0).decide(f), RepairDecision::Planner);   // 100 + 9 < 110
  EXPECT_EQ(LatencyStrategy(9.0, 1.02).decide(f), RepairDecision::Local);  // 102 + 9 is not < 110
}

TEST(RepairStrategy, TheRunsStrategyFromItsParameters) {
  glocal::RunConfig c;
  c.approach = glocal::Approach::Planner;
  EXPECT_EQ(makeRepairStrategy(c), nullptr);
  c.approach = glocal::Approach::Agents;
  EXPECT_EQ(makeRepairStrategy(c), nullptr);
  RepairForecast f;
  f.current_s = 100.0;
  f.planner_s = 100.0;
  f.local_s = 1e9;
  f.tasks = 100;
  c.approach = glocal::Approach::Glocal;
  EXPECT_EQ(makeRepairStrategy(c)->decide(f), RepairDecision::Local) << "glocal is the paper's rule";
  c.approach = glocal::Approach::Adaptive;
  c.replan_strategy = glocal::ReplanStrategy::Latency;
  c.strategy_planner_factor = 1.0;
  c.replan_ticks = 20;
  c.tick_s = 2.0;
  c.expected_replan_ticks = 1;
  f.local_s = 139.0;  // deterministic model: the cost is replan_ticks x tick_s = 40 s
  EXPECT_EQ(makeRepairStrategy(c)->decide(f), RepairDecision::Local);
  f.local_s = 141.0;
  EXPECT_EQ(makeRepairStrategy(c)->decide(f), RepairDecision::Planner);
  c.replan_model = glocal::ReplanModel::Realtime;  // now expected_replan_ticks: 2 s
  f.local_s = 103.0;
  EXPECT_EQ(makeRepairStrategy(c)->decide(f), RepairDecision::Planner);
  c.strategy_planner_factor = 1.25;  // the planner estimated at 125 s: 127 is not < 103
  EXPECT_EQ(makeRepairStrategy(c)->decide(f), RepairDecision::Local);
  c.replan_strategy = glocal::ReplanStrategy::TaskCount;
  c.strategy_max_tasks = 100;
  EXPECT_EQ(makeRepairStrategy(c)->decide(f), RepairDecision::Local);
}

TEST(SeededReplies, TheFirstCheckFindsWhatHadArrivedAndNothingDependsOnArrivalOrder) {
  std::vector<Reply> replies;
  for (const char* name : {"a1", "a2", "a3", "a4", "a5", "a6", "a7", "a8", "a9"}) replies.push_back(Reply{name, 0, 1});
  // A check period longer than every delay: the first check finds them all.
  EXPECT_EQ(firstSeededReplies(replies, 7, 40, 3, 0.01, 0.01).size(), replies.size());
  // A check period far shorter than any gap: only the earliest, which is the one with the
  // smallest delay.
  const auto earliest = firstSeededReplies(replies, 7, 40, 3, 0.01, 1e-12);
  ASSERT_EQ(earliest.size(), 1u);
  for (const Reply& r : replies) {
    EXPECT_LE(seededReplyDelay_s(7, 40, 3, earliest[0].agent, 0.01), seededReplyDelay_s(7, 40, 3, r.agent, 0.01));
  }
  // Replies that came in another order give the same answer; another tick, task or seed draws anew.
  std::vector<Reply> reversed(replies.rbegin(), replies.rend());
  const auto a = firstSeededReplies(replies, 7, 40, 3, 0.01, 0.002);
  const auto b = firstSeededReplies(reversed, 7, 40, 3, 0.01, 0.002);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].agent, b[i].agent);
  EXPECT_NE(seededReplyDelay_s(7, 40, 3, "a1", 0.01), seededReplyDelay_s(7, 41, 3, "a1", 0.01));
  EXPECT_NE(seededReplyDelay_s(7, 40, 3, "a1", 0.01), seededReplyDelay_s(7, 40, 4, "a1", 0.01));
  EXPECT_NE(seededReplyDelay_s(7, 40, 3, "a1", 0.01), seededReplyDelay_s(8, 40, 3, "a1", 0.01));
  EXPECT_TRUE(firstSeededReplies({}, 7, 40, 3, 0.01, 0.002).empty());
}

TEST(SeededReplies, DelaysAreUniformOverTheirRange) {
  // 9 responders, delays uniform in [0, 0.01), checks every 0.002: over many requests the first
  // check finds k replies with k spread around what the uniform model gives (mean 2.1: the
  // earliest of 9 plus those in the same 2 ms slot). Bounds are loose on purpose: this checks
  // the model is neither "all" nor "one".
  std::vector<Reply> replies;
  for (const char* name : {"a1", "a2", "a3", "a4", "a5", "a6", "a7", "a8", "a9"}) replies.push_back(Reply{name, 0, 1});
  double found = 0, delays = 0;
  const int n = 2000;
  for (int task = 0; task < n; ++task) {
    found += static_cast<double>(firstSeededReplies(replies, 3, 10, task, 0.01, 0.002).size());
    delays += seededReplyDelay_s(3, 10, task, "a1", 0.01);
  }
  EXPECT_NEAR(delays / n, 0.005, 0.0005);
  EXPECT_GT(found / n, 1.2);
  EXPECT_LT(found / n, 3.0);
}
