#include <gtest/gtest.h>

#include "glocal_agent/agent_core.h"
#include "test_worlds.h"

using namespace glocal_agent;

namespace {
// Three agents on a line; a0 and a1 can do "c", a2 only "d" (test_worlds.h).
glocal::Mission mission() { return glocal_test::lineMission("core"); }

WorldView world(const glocal::Mission& m) { return glocal_test::startWorld(m); }

PlanView plan(std::uint64_t id, std::vector<int> tasks, std::uint32_t requested = 0, std::uint32_t effective = 0) {
  return PlanView{id, requested, effective, std::move(tasks)};
}
}  // namespace

TEST(AgentCore, WaitsForTheInitialPlanThenExecutes) {
  const auto m = mission();
  AgentCore core(m, 0, 1.0, {});
  EXPECT_EQ(core.tick(0), AgentCore::TickStatus::WaitForPlan);
  core.offerPlan(plan(0, {0}));
  EXPECT_EQ(core.tick(0), AgentCore::TickStatus::Done);
  EXPECT_EQ(core.completedNow(), std::vector<int>{0});  // 10 m at 10 m/s, duration 0
  EXPECT_EQ(core.stateMachine().mode(), Mode::Idle);
}

TEST(AgentCore, PendingTasksOfTheFailedAgentMinusPerceivedComplete) {
  const auto m = mission();
  AgentCore core(m, 0, 1.0, {});
  auto w = world(m);
  w.allocated[1] = {1, 2};
  w.completed[1] = true;
  core.observeWorld(w);
  EXPECT_EQ(core.onFailure(1), std::vector<int>{2});
  EXPECT_FALSE(core.broken());
  EXPECT_TRUE(core.onFailure(0).empty());
  EXPECT_TRUE(core.broken());
}

TEST(AgentCore, ExpectsRepliesFromTheOtherLiveAgentsOnly) {
  const auto m = mission();
  AgentCore core(m, 0, 1.0, {});
  auto w = world(m);
  core.observeWorld(w);
  EXPECT_EQ(core.othersAlive(), 2u);  // a1, a2; never itself
  w.broken[1] = true;
  core.observeWorld(w);
  EXPECT_EQ(core.othersAlive(), 1u);
}

TEST(AgentCore, RepliesComeFromTheSnapshotOfTheRound) {
  const auto m = mission();
  AgentCore core(m, 1, 1.0, {});
  core.offerPlan(plan(0, {}));
  core.tick(0);
  core.observeWorld(world(m));
  core.onFailure(0);
  const Reply before = core.replyTo(2);  // from (100, 0): 50 m
  EXPECT_DOUBLE_EQ(before.utility, 1.0 / 50.0);
  core.award(1);                          // winning t1 does not change this round's replies
  EXPECT_DOUBLE_EQ(core.replyTo(2).utility, before.utility);
  EXPECT_EQ(core.replyTo(3).willingness, -1.0);
}

TEST(AgentCore, RepliesUseWhereTheAgentIsNowAndItsRoute) {
  // a0 drives towards t2 (150, 0) at 10 m/s; after 5 ticks it stands at (50, 0). eq. 2-3 for t0
  // at (10, 0): min(|50 - 10|, |150 - 10|) = 40 m; from its start (0, 0) it would be 10 m.
  const auto m = mission();
  AgentCore core(m, 0, 1.0, {});
  core.offerPlan(plan(0, {2}));
  for (std::uint32_t t = 0; t < 5; ++t) core.tick(t);
  ASSERT_DOUBLE_EQ(core.executor().position().x, 50.0);
  core.observeWorld(world(m));
  core.onFailure(1);
  EXPECT_DOUBLE_EQ(core.replyTo(0).utility, 1.0 / 40.0);
  // t3 (210, 0) is closer to its allocated t2 (60 m) than to the agent (160 m).
  EXPECT_DOUBLE_EQ(core.replyTo(3).utility, 1.0 / 60.0);
}

TEST(AgentCore, WonTasksJoinAtTheNextTickInTaskOrder) {
  const auto m = mission();
  AgentCore core(m, 1, 1.0, {});
  core.offerPlan(plan(0, {}));
  core.tick(0);
  core.award(2);
  core.award(1);
  core.tick(1);
  // t1 (10 m away) is done in the tick; t2 remains.
  EXPECT_EQ(core.completedNow(), std::vector<int>{1});
  EXPECT_EQ(core.executor().currentTask(), 2);
  EXPECT_EQ(core.stateMachine().mode(), Mode::Execute);
}

TEST(AgentCore, IdlesWhileReplanPendingAndWaitsForTheDeterministicPlan) {
  const auto m = mission();
  AgentCore core(m, 0, 1.0, ReplanTiming{true, 3});
  core.offerPlan(plan(0, {2}));
  core.tick(0);
  auto w = world(m);
  w.replan_pending = true;
  w.replan_requested_tick = 1;
  core.observeWorld(w);
  EXPECT_EQ(core.tick(2), AgentCore::TickStatus::Done);
  EXPECT_TRUE(core.executor().empty());  // dropped its tasks
  const double x = core.executor().position().x;
  EXPECT_EQ(core.tick(3), AgentCore::TickStatus::Done);
  EXPECT_EQ(core.executor().position().x, x);  // idle: not moving
  EXPECT_EQ(core.tick(4), AgentCore::TickStatus::WaitForPlan);  // due at 1 + 3
  core.offerPlan(plan(1, {0, 2}, 1, 4));
  EXPECT_EQ(core.tick(4), AgentCore::TickStatus::Done);
  EXPECT_EQ(core.completedNow(), std::vector<int>{0});  // it stood 0 m from t0
  EXPECT_DOUBLE_EQ(core.executor().position().x, 20.0);
  // The world still says "pending" for a tick: the adopted plan answers it, no more idling.
  EXPECT_EQ(core.tick(5), AgentCore::TickStatus::Done);
  EXPECT_DOUBLE_EQ(core.executor().position().x, 30.0);
}

TEST(AgentCore, RealTimeReplanIdlesUntilThePlanArrivesThenAdoptsIt) {
  // a0 is on its way to t2 (150 m) when the re-plan is requested: from then on it drops its
  // tasks and stands still, however long the planner takes, and never waits for a tick.
  const auto m = mission();
  AgentCore core(m, 0, 1.0, ReplanTiming{false, 2});
  core.offerPlan(plan(0, {2}));
  core.tick(0);
  core.tick(1);
  EXPECT_DOUBLE_EQ(core.executor().position().x, 20.0);  // 10 m per tick
  auto w = world(m);
  w.replan_pending = true;
  w.replan_requested_tick = 1;
  core.observeWorld(w);
  for (std::uint32_t t = 2; t < 20; ++t) {
    EXPECT_EQ(core.tick(t), AgentCore::TickStatus::Done) << "tick " << t;
    EXPECT_TRUE(core.executor().empty()) << "tick " << t;
    EXPECT_DOUBLE_EQ(core.executor().position().x, 20.0) << "moved while the re-plan was pending, tick " << t;
    EXPECT_TRUE(core.completedNow().empty());
    EXPECT_EQ(core.stateMachine().mode(), Mode::Idle);
  }
  core.offerPlan(plan(1, {1}, 1, 0));  // effective 0: on arrival
  core.tick(20);
  EXPECT_DOUBLE_EQ(core.executor().position().x, 30.0);  // on its way to t1 (x = 90)
  EXPECT_EQ(core.executor().currentTask(), 1);
  EXPECT_EQ(core.stateMachine().mode(), Mode::Execute);
}

TEST(AgentCore, BrokenAgentNeitherMovesNorCompletes) {
  const auto m = mission();
  AgentCore core(m, 0, 1.0, {});
  core.offerPlan(plan(0, {1}));
  core.tick(0);
  core.onFailure(0);
  const double x = core.executor().position().x;
  core.tick(1);
  EXPECT_TRUE(core.completedNow().empty());
  EXPECT_EQ(core.executor().position().x, x);
  core.award(2);
  core.tick(2);
  EXPECT_TRUE(core.executor().empty());
}

TEST(TickRunnable, ATickWaitsForTheWorldStateOfTheTickBefore) {
  EXPECT_TRUE(tickRunnable(0, -1));   // tick 0 needs no world state
  EXPECT_FALSE(tickRunnable(1, -1));  // tick 1 needs world state 0
  EXPECT_TRUE(tickRunnable(1, 0));
  EXPECT_FALSE(tickRunnable(8, 6));   // the clock's tick 8 overtook world state 7
  EXPECT_TRUE(tickRunnable(8, 7));
  EXPECT_TRUE(tickRunnable(7, 7));    // a tick already run is the caller's business, not a wait
}
