// The environment's orchestration (EnvironmentSession, OrphanedReplan) on the Referee tests'
// analytic world (referee_fixtures.h: a0 holds t0, t1; a1 holds t2, the only task needing d, and
// is the only agent with d; a2 is idle; t3 is held by nobody; a0 fails at tick 15 with one
// failure). Times are made-up seconds: the session never reads a clock.
#include <gtest/gtest.h>

#include <limits>

#include "glocal_environment/environment_session.h"
#include "glocal_environment/orphaned_replan.h"
#include "referee_fixtures.h"

using namespace glocal_environment;
using namespace glocal_environment::fixtures;

namespace {
void closeWith(EnvironmentSession& s, std::vector<AgentReport> reports, double now_s = 0.0) {
  for (auto& r : reports) EXPECT_TRUE(s.acceptReport(r)) << "agent " << r.agent << " tick " << r.tick;
  ASSERT_TRUE(s.closeTick(now_s));
}
}  // namespace

TEST(EnvironmentSession, TheEndComesOnceAndNoInputIsTakenAfterIt) {
  const auto m = mission();
  EnvironmentSession s(m, config(0), 1, 0.0);
  for (std::uint32_t t = 0; t <= 2; ++t) closeWith(s, before(t));
  const std::optional<MissionResult> result = s.finish(1.5);
  ASSERT_TRUE(result);
  EXPECT_DOUBLE_EQ(result->wall_time_s, 1.5);
  EXPECT_TRUE(s.finished());
  EXPECT_FALSE(s.finish(2.0));  // once
  for (auto& r : before(3)) EXPECT_FALSE(s.acceptReport(r));
  EXPECT_FALSE(s.closeTick(3.0));
  EXPECT_FALSE(s.planArrived(0, 0, 0));
  EXPECT_FALSE(s.agentLeft(0, FailureCause::Crash));
  EXPECT_FALSE(s.stalled(1e6, false));          // a finished run never stalls
  EXPECT_EQ(s.referee().collectingTick(), 3u);  // nothing after the end got in
}

TEST(EnvironmentSession, AShutdownKeepsWhatWasDoneAndSaysWhichTickItInterrupted) {
  const auto m = mission();
  EnvironmentSession s(m, config(0), 1, 0.0);
  for (std::uint32_t t = 0; t <= 2; ++t) closeWith(s, before(t));
  const std::optional<MissionResult> result = s.finishShutDown(0.5, "the relay died; ");
  ASSERT_TRUE(result);
  EXPECT_EQ(result->aborted, "the relay died; shut down before the end, while tick 3 was being collected");
  EXPECT_FALSE(s.finishShutDown(0.6, ""));  // once
}

TEST(EnvironmentSession, ANoticeGoesInOrderAndOnlyThoseItMayHaveReachedAreAwaited) {
  const auto m = mission();
  EnvironmentSession s(m, config(1), 1, 0.0);
  for (std::uint32_t t = 0; t <= 14; ++t) closeWith(s, before(t));
  for (auto& r : before(15)) s.acceptReport(r);
  const auto out = s.closeTick(0.0);
  ASSERT_TRUE(out && out->failed_agent);
  using D = EnvironmentSession::Delivery;
  std::vector<int> asked;
  // a0 answers, a1's call fails (never sent), a2 does not answer in time (it may have it).
  const std::vector<int> told = s.tellInOrder(*out, [&](int a) {
    asked.push_back(a);
    return a == 0 ? D::Answered : a == 1 ? D::Failed : D::Unanswered;
  });
  EXPECT_EQ(asked, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(told, (std::vector<int>{0, 2}));
  // The mission ends during the round (the watchdog): nobody is asked after that.
  asked.clear();
  s.tellInOrder(*out, [&](int a) {
    asked.push_back(a);
    s.finish(1.0);
    return D::Answered;
  });
  EXPECT_EQ(asked, std::vector<int>{0});
}

TEST(EnvironmentSession, TheBarrierStateIsTheLastAnnouncedTickLessWhoLeftSince) {
  const auto m = mission();
  EnvironmentSession s(m, config(0), 1, 0.0);
  EXPECT_FALSE(s.barrierState());  // nothing announced yet
  for (std::uint32_t t = 0; t <= 4; ++t) closeWith(s, before(t));
  s.announced(4, {"a0", "a2"});
  ASSERT_TRUE(s.barrierState());
  EXPECT_EQ(s.barrierState()->tick, 4u);
  EXPECT_EQ(s.barrierState()->awaited, (std::vector<std::string>{"a0", "a2"}));
  ASSERT_TRUE(s.agentLeft(2, FailureCause::Crash));
  EXPECT_EQ(s.barrierState()->awaited, std::vector<std::string>{"a0"});
  s.announced(5, {});
  EXPECT_EQ(s.barrierState()->tick, 5u);
  EXPECT_TRUE(s.barrierState()->awaited.empty());
  // Told, then declared failed before the tick's report went out: not awaited.
  s.announced(5, {"a0", "a2"});
  EXPECT_EQ(s.barrierState()->awaited, std::vector<std::string>{"a0"});
}

TEST(EnvironmentSession, AStallNamesTheTickAndTheAgentsItWaitsFor) {
  const auto m = mission();
  Stall stall;
  stall.tick = 7;
  stall.missing = {0, 2};
  stall.ready = true;
  EXPECT_EQ(stall.why(m), "stalled at tick 7 waiting for a0, a2");
  EXPECT_EQ(stall.waitingFor(m), "a0, a2");
  stall.missing.clear();
  EXPECT_EQ(stall.why(m), "stalled at tick 7");
  EXPECT_EQ(stall.waitingFor(m), "none");
  stall.ready = false;
  EXPECT_EQ(stall.why(m), "stalled before the start: not all nodes connected");
}

TEST(EnvironmentSession, ATickClosesOnlyWhenEveryLiveAgentIsIn) {
  const auto m = mission();
  EnvironmentSession s(m, config(0), 1, 0.0);
  EXPECT_FALSE(s.ticking());
  const auto reports = before(0);
  EXPECT_TRUE(s.acceptReport(reports[0]));
  EXPECT_TRUE(s.acceptReport(reports[1]));
  EXPECT_FALSE(s.closeTick(0.0));  // a2's state is missing
  EXPECT_FALSE(s.ticking());
  EXPECT_TRUE(s.acceptReport(reports[2]));
  const auto out = s.closeTick(0.0);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->tick, 0u);
  EXPECT_TRUE(s.ticking());
}

TEST(EnvironmentSession, AnInjectedVictimIsToldFirstThenEverySurvivor) {
  const auto m = mission();
  EnvironmentSession s(m, config(1), 1, 0.0);
  for (std::uint32_t t = 0; t <= 14; ++t) closeWith(s, before(t));
  for (auto& r : before(15)) s.acceptReport(r);
  const auto out = s.closeTick(0.0);
  ASSERT_TRUE(out && out->failed_agent);
  EXPECT_EQ(*out->failed_agent, 0);
  EXPECT_EQ(s.noticeOrder(*out), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(s.noticeLine(*out), "a0 fails at tick 15 (1 of 1)");
  const WorldSnapshot w = s.snapshot(15);
  EXPECT_TRUE(w.agents[0].broken);
  EXPECT_FALSE(w.agents[1].broken);
  ASSERT_TRUE(w.agents[1].latest);
  EXPECT_EQ(w.agents[1].latest->allocated, std::vector<int>{2});
  EXPECT_EQ(w.completed, (std::vector<bool>{false, false, false, false}));
}

TEST(EnvironmentSession, ADeadAgentIsAskedNothing) {
  const auto m = mission();
  EnvironmentSession s(m, config(0), 1, 0.0);
  for (std::uint32_t t = 0; t <= 4; ++t) closeWith(s, before(t));
  const auto left = s.agentLeft(2, FailureCause::Crash);
  ASSERT_TRUE(left);
  EXPECT_FALSE(left->before_start);
  EXPECT_EQ(left->tick, 5u);
  EXPECT_FALSE(s.agentLeft(2, FailureCause::Hang));  // once
  for (auto& r : without(before(5), 2)) s.acceptReport(r);
  const auto out = s.closeTick(0.0);
  ASSERT_TRUE(out && out->failed_agent);
  EXPECT_EQ(s.noticeOrder(*out), (std::vector<int>{0, 1}));
  // a2 held nothing; t3 is held by nobody: one task to repair.
  EXPECT_EQ(s.noticeLine(*out), "a2's failure (crash) announced at tick 5, 1 task(s) to repair");
}

TEST(EnvironmentSession, AgentsGoneBeforeTheStartAreListedInOrder) {
  const auto m = mission();
  EnvironmentSession s(m, config(0), 1, 0.0);
  auto left = s.agentLeft(1, FailureCause::Hang);
  ASSERT_TRUE(left);
  EXPECT_TRUE(left->before_start);
  EXPECT_EQ(left->gone_before_start, std::vector<std::string>{"a1"});
  left = s.agentLeft(0, FailureCause::Crash);
  ASSERT_TRUE(left);
  EXPECT_EQ(left->gone_before_start, (std::vector<std::string>{"a1", "a0"}));
  EXPECT_EQ(s.goneBeforeStart(), (std::vector<std::string>{"a1", "a0"}));
  EXPECT_EQ(s.brokenAgents(), (std::vector<bool>{true, true, false}));
}

TEST(EnvironmentSession, TheStallClockWaitsForThePlannerBeforeTickZeroOnly) {
  const auto m = mission();
  glocal::RunConfig c = config(0);
  c.stall_timeout_s = 10.0;
  EnvironmentSession s(m, c, 1, 0.0);
  EXPECT_FALSE(s.stalled(9.0, false));
  EXPECT_FALSE(s.stalled(30.0, true));  // only the planner is missing: no stall, the clock restarts
  const auto unready = s.stalled(41.0, false);
  ASSERT_TRUE(unready);  // 11 s with nodes missing
  EXPECT_DOUBLE_EQ(unready->idle_s, 11.0);
  EXPECT_FALSE(unready->ready);
  s.markReady();
  EXPECT_FALSE(s.stalled(60.0, false));  // ready, but plan 0 not out yet
  s.planArrived(0, 0, 0);                // plan 0 is out
  EXPECT_EQ(s.plannerStarts(), 1);
  EXPECT_FALSE(s.stalled(69.0, false));
  const auto stall = s.stalled(70.5, false);  // plan 0 out at 60: tick 0 was due by 70
  ASSERT_TRUE(stall);
  EXPECT_TRUE(stall->ready);
  EXPECT_EQ(stall->tick, 0u);
  EXPECT_EQ(stall->missing, (std::vector<int>{0, 1, 2}));
  closeWith(s, before(0), 71.0);  // a close is progress
  EXPECT_FALSE(s.stalled(80.0, false));
  EXPECT_TRUE(s.stalled(81.0, false));
}

TEST(EnvironmentSession, OnlyTheFirstPlannerLockStartsAReplan) {
  const auto m = mission();
  EnvironmentSession s(m, config(0), 1, 0.0);
  for (std::uint32_t t = 0; t <= 9; ++t) closeWith(s, before(t));
  const auto first = s.lockPlanner("a1", true);
  EXPECT_TRUE(first.result.granted);
  EXPECT_TRUE(first.started_replan);
  EXPECT_EQ(first.tick, 9u);
  const auto second = s.lockPlanner("a2", true);
  EXPECT_FALSE(second.result.granted);
  EXPECT_EQ(second.result.holder, "a1");
  EXPECT_FALSE(second.started_replan);
}

TEST(OrphanedReplan, AReplanNeverServedAbortsTheMission) {
  const auto m = mission();
  EnvironmentSession s(m, config(0), 1, 0.0);
  for (std::uint32_t t = 0; t <= 9; ++t) closeWith(s, before(t));
  s.lockPlanner("a2", true);
  const auto left = s.agentLeft(2, FailureCause::Crash);
  ASSERT_TRUE(left && left->orphaned_replan);
  EXPECT_EQ(*left->orphaned_replan, 9u);
  int requests = 0;
  OrphanedReplan follower(s, [&](std::uint32_t tick) {
    EXPECT_EQ(tick, 9u);
    ++requests;
    return false;  // the planner is unreachable
  });
  EXPECT_TRUE(follower.follow(9, glocal::ReplanRetryPolicy{2, 0.001, 0.01}));
  EXPECT_EQ(requests, 3);  // the first and two retries
  for (auto& r : without(before(10), 2)) s.acceptReport(r);
  const auto out = s.closeTick(0.0);
  ASSERT_TRUE(out);
  EXPECT_TRUE(out->finished);
  EXPECT_EQ(out->aborted, "the re-plan of tick 9 was never served (planner unreachable)");
}

TEST(OrphanedReplan, AServedReplanLeavesTheMissionAlone) {
  const auto m = mission();
  EnvironmentSession s(m, config(0), 1, 0.0);
  for (std::uint32_t t = 0; t <= 9; ++t) closeWith(s, before(t));
  s.lockPlanner("a2", true);
  ASSERT_TRUE(s.agentLeft(2, FailureCause::Crash));
  OrphanedReplan follower(s, [&](std::uint32_t tick) { return s.planArrived(1, tick, 14); });
  EXPECT_FALSE(follower.follow(9, glocal::ReplanRetryPolicy{2, 0.001, 5.0}));
  EXPECT_FALSE(s.abortUnservedReplan(9));  // served: nothing to abort
}

TEST(EnvironmentSessionBoundary, ALockInAnUnknownOrDeadNameOrForAnUnknownTaskIsRefusedAndChangesNothing) {
  const auto m = mission();
  EnvironmentSession s(m, config(0), 1, 0.0);
  for (std::uint32_t t = 0; t <= 9; ++t) closeWith(s, before(t));
  for (const auto& [agent, task] :
       std::vector<std::pair<std::string, std::string>>{{"intruder", "t3"}, {"", "t3"}, {"a0", "no_such_task"}}) {
    const LockResult r = s.lockTask(agent, task, true);
    EXPECT_FALSE(r.granted) << agent << " " << task;
    EXPECT_EQ(r.holder, "") << agent << " " << task;
  }
  EXPECT_TRUE(s.lockTask("a2", "t3", true).granted);  // t3 stayed free
  const auto intruder = s.lockPlanner("intruder", true);
  EXPECT_FALSE(intruder.result.granted);
  EXPECT_FALSE(intruder.started_replan);
  EXPECT_FALSE(s.referee().replanPending());
  ASSERT_TRUE(s.agentLeft(0, FailureCause::Crash));
  EXPECT_FALSE(s.lockPlanner("a0", true).result.granted);  // out of the mission
  EXPECT_FALSE(s.lockTask("a0", "t1", true).granted);
  const auto real = s.lockPlanner("a1", true);
  EXPECT_TRUE(real.result.granted);
  EXPECT_TRUE(real.started_replan);
}

TEST(EnvironmentSessionBoundary, AStateWithABadNumberCodeOrTaskIsRefused) {
  const auto m = mission();
  EnvironmentSession s(m, config(0), 1, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  std::vector<AgentReport> bad(6, before(0)[0]);
  bad[0].position.x = nan;
  bad[1].position.y = inf;
  bad[2].work_done_s = -1.0;
  bad[3].mode = 9;
  bad[4].current_task = 4;  // the mission has t0..t3
  bad[5].allocated = {0, 7};
  for (const auto& r : bad) EXPECT_FALSE(s.acceptReport(r));
  AgentReport stranger = before(0)[0];
  stranger.agent = 3;
  EXPECT_FALSE(s.acceptReport(stranger));
  const auto good = before(0);
  EXPECT_TRUE(s.acceptReport(good[1]));
  EXPECT_TRUE(s.acceptReport(good[2]));
  EXPECT_FALSE(s.closeTick(0.0));  // no refused state stood in for a0's
  EXPECT_TRUE(s.acceptReport(good[0]));
  EXPECT_TRUE(s.closeTick(0.0));
}
