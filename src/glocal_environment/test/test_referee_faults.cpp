// Real faults in the referee (docs/faults.md: an agent whose process died or hung is declared
// failed, the tick stops waiting for it, and its tasks are announced for repair at the next
// closed tick — computed here by hand from the fixture's allocations (referee_fixtures.h:
// a0 holds t0, t1; a1 holds t2, the only task needing d, and a1 is the only agent with d; a2 is
// idle; t3 is held by nobody).
#include <gtest/gtest.h>

#include "glocal_environment/referee.h"
#include "referee_fixtures.h"

using namespace glocal_environment;
using namespace glocal_environment::fixtures;

TEST(RefereeFaults, CrashedAgentIsNoLongerAwaitedAndItsTasksAreAnnouncedAtTheNextClosedTick) {
  const auto m = mission();
  Referee r(m, config(0), 1);
  for (std::uint32_t t = 0; t <= 4; ++t) close(r, before(t));
  EXPECT_TRUE(r.lockTask("a0", "t3", true).granted);  // a0 dies holding a task lock
  for (auto& rep : without(before(5), 0)) EXPECT_TRUE(r.acceptReport(rep));
  EXPECT_FALSE(r.tickReady());  // a0's state of tick 5 is missing
  EXPECT_TRUE(r.agentLeft(0, FailureCause::Crash));
  EXPECT_FALSE(r.agentLeft(0, FailureCause::Hang));  // once
  EXPECT_TRUE(r.tickReady());
  EXPECT_TRUE(r.lockTask("a2", "t3", true).granted);  // its lock was released at once
  EXPECT_FALSE(r.acceptReport(before(5)[0]));  // a dead agent's state no longer counts
  const TickOutcome t5 = r.closeTick();
  ASSERT_TRUE(t5.failed_agent);
  EXPECT_EQ(*t5.failed_agent, 0);
  EXPECT_EQ(t5.cause, FailureCause::Crash);
  // a0's pending tasks in its order, then t3, which no live agent holds (a task just awarded to
  // the dead agent would look the same: in nobody's state).
  EXPECT_EQ(t5.repair_tasks, (std::vector<int>{0, 1, 3}));
  ASSERT_EQ(r.result().failures.size(), 1u);
  EXPECT_EQ(r.result().failures[0].tasks, (std::vector<int>{0, 1, 3}));  // what the result file lists
  EXPECT_EQ(r.result().failures[0].cause, FailureCause::Crash);
  EXPECT_EQ(r.result().failures[0].tick, 5u);
  EXPECT_EQ(r.result().failures[0].detected_tick, 5u);
  // Nobody called the planner in the negotiation round: a local repair.
  close(r, after(6));
  EXPECT_EQ(r.result().failures[0].repaired_by, "agents");
  EXPECT_EQ(r.result().replans_agents, 1);
}

TEST(RefereeFaults, CompletedTasksAreNotRepairedAndADeadAgentsStateOfTheTickIsDropped) {
  const auto m = mission();
  Referee r(m, config(0), 1);
  close(r, before(0));
  // Tick 1: a0 reports t0 done, then dies before the tick closes; its completion is not credited.
  EXPECT_TRUE(r.acceptReport(report(0, 1, {100, 0}, {1}, {0})));
  EXPECT_TRUE(r.agentLeft(0, FailureCause::Hang));
  for (auto& rep : without(before(1), 0)) r.acceptReport(rep);
  const TickOutcome t1 = r.closeTick();
  EXPECT_FALSE(r.world().complete(0));
  EXPECT_EQ(t1.repair_tasks, (std::vector<int>{0, 1, 3}));  // its last closed state: t0, t1
  // Tick 2: a1 took a0's tasks in the round of tick 1 and completes t3; a2 dies meanwhile.
  r.agentLeft(2, FailureCause::Crash);
  const TickOutcome t2 = close(r, {report(1, 2, {0, 50}, {2, 0, 1}, {3})});
  ASSERT_TRUE(t2.failed_agent);
  EXPECT_EQ(*t2.failed_agent, 2);
  EXPECT_TRUE(t2.repair_tasks.empty());  // a2 held nothing, a1 holds the rest, t3 is done
  EXPECT_EQ(r.result().failures[0].repaired_by, "agents");  // a0's round, closed at tick 2
  EXPECT_EQ(r.result().failures[1].detected_tick, 2u);
  EXPECT_EQ(r.result().failures[1].tick, 2u);
  close(r, {report(1, 3, {0, 50}, {2, 0, 1})});
  EXPECT_EQ(r.result().failures[1].repaired_by, "");  // nothing to repair: no round to classify
  EXPECT_EQ(r.result().replans_agents, 1);            // a0's round only
}

TEST(RefereeFaults, RealFaultDuringAPendingReplanWaitsForThePlanAndOneTickMore) {
  const auto m = mission();
  Referee r(m, config(0), 1);
  for (std::uint32_t t = 0; t <= 9; ++t) close(r, before(t));
  EXPECT_TRUE(r.lockPlanner("a1", true).granted);  // requested at 9, due at 14
  r.agentLeft(2, FailureCause::Hang);              // detected while tick 10 is collected
  for (std::uint32_t t = 10; t <= 13; ++t) EXPECT_FALSE(close(r, without(before(t), 2)).failed_agent);
  for (auto& rep : without(before(14), 2)) r.acceptReport(rep);
  EXPECT_TRUE(r.planArrived(1, 9, 14));
  const TickOutcome t14 = r.closeTick();
  EXPECT_TRUE(t14.replan_delivered);
  EXPECT_FALSE(t14.failed_agent);  // the agents' states of 14 may predate the plan
  const TickOutcome t15 = close(r, without(before(15), 2));
  ASSERT_TRUE(t15.failed_agent);
  EXPECT_EQ(*t15.failed_agent, 2);
  EXPECT_EQ(t15.cause, FailureCause::Hang);
  EXPECT_EQ(r.result().failures[0].detected_tick, 10u);
  EXPECT_EQ(r.result().failures[0].tick, 15u);
}

TEST(RefereeFaults, RealFaultGoesFirstAndAnInjectedFailureDueThenFollowsAtTheNextTick) {
  const auto m = mission();
  Referee r(m, config(1), 1);
  EXPECT_EQ(run(r, 0, 14, before), std::nullopt);  // the injected failure is due at 15
  r.agentLeft(2, FailureCause::Crash);
  const TickOutcome t15 = close(r, without(before(15), 2));
  ASSERT_TRUE(t15.failed_agent);
  EXPECT_EQ(*t15.failed_agent, 2);
  EXPECT_EQ(t15.cause, FailureCause::Crash);
  const TickOutcome t16 = close(r, without(before(16), 2));
  ASSERT_TRUE(t16.failed_agent);
  EXPECT_EQ(*t16.failed_agent, 0);
  EXPECT_EQ(t16.cause, FailureCause::Injected);
  EXPECT_EQ(r.failuresInjected(), 1);  // a real fault is not one of the paper's injected failures
}

TEST(RefereeFaults, ATaskNoSurvivorCanDoEndsTheMissionWithTheReason) {
  const auto m = mission();
  Referee r(m, config(0), 1);
  close(r, before(0));
  r.agentLeft(1, FailureCause::Crash);  // the only agent with d, holding t2
  const TickOutcome t1 = close(r, without(before(1), 1));
  EXPECT_TRUE(t1.finished);
  EXPECT_EQ(t1.aborted, "no live agent has capability 'd' for t2 after a1's crash");
  EXPECT_EQ(r.result().aborted, t1.aborted);
}

TEST(RefereeFaults, ADeadPlannerLockHolderLeavesItsReplanToTheEnvironment) {
  const auto m = mission();
  Referee r(m, config(0), 1);
  for (std::uint32_t t = 0; t <= 9; ++t) close(r, before(t));
  r.lockPlanner("a2", true);
  EXPECT_EQ(r.takeOrphanedReplan(), std::nullopt);  // its holder is alive
  r.agentLeft(2, FailureCause::Crash);
  EXPECT_EQ(r.takeOrphanedReplan(), std::optional<std::uint32_t>(9));
  EXPECT_EQ(r.takeOrphanedReplan(), std::nullopt);  // once

  // The plan was already in when its requester died: nothing to follow up.
  Referee q(m, config(0), 1);
  for (std::uint32_t t = 0; t <= 9; ++t) close(q, before(t));
  q.lockPlanner("a2", true);
  EXPECT_TRUE(q.planArrived(1, 9, 14));
  q.agentLeft(2, FailureCause::Crash);
  EXPECT_EQ(q.takeOrphanedReplan(), std::nullopt);
}

TEST(RefereeFaults, PlannerLockGivenUpBeforeThePlanEndsTheMission) {
  const auto m = mission();
  Referee r(m, config(0), 1);
  for (std::uint32_t t = 0; t <= 9; ++t) close(r, before(t));
  r.lockPlanner("a1", true);
  for (std::uint32_t t = 10; t <= 13; ++t) close(r, before(t));
  for (auto& rep : before(14)) r.acceptReport(rep);
  EXPECT_FALSE(r.tickReady());  // deterministic model: 14 waits for the plan
  EXPECT_TRUE(r.lockPlanner("a1", false).granted);  // every retry failed
  ASSERT_TRUE(r.tickReady());
  const TickOutcome out = r.closeTick();
  EXPECT_TRUE(out.finished);
  EXPECT_EQ(out.aborted, "the re-plan requested at tick 9 by a1 was never served (planner unreachable)");
}
