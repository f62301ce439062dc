// The Referee in wall time (docs/design.md §16): a negotiation round may outlast its tick, so
// the rules that end a round wait for every agent told of it to report its negotiation over.
// On the analytic world of referee_fixtures.h: with low = high = 0.5, a failure is drawn at
// t_rp + 0.5 m_D; a0 fails at 15 (m_D 30 from tick 0), and after it m_D = 20 (a1's t2, a2's t1).
#include <gtest/gtest.h>

#include "glocal_environment/referee.h"
#include "referee_fixtures.h"

using namespace glocal_environment;
using namespace glocal_environment::fixtures;

namespace {
glocal::RunConfig wall(int failures) {
  glocal::RunConfig c = config(failures);
  c.time = glocal::TimeMode::Wall;
  c.replan_model = glocal::ReplanModel::Realtime;
  return c;
}
}  // namespace

TEST(RefereeWall, ARoundKeepsItsLocksAndRepairOpenUntilEveryToldAgentReportedItOver) {
  const auto m = mission();
  Referee r(m, wall(2), 1);
  ASSERT_EQ(run(r, 0, 15, before), std::make_optional(std::make_pair(15u, 0)));
  EXPECT_TRUE(r.roundOpen());
  r.roundTold(15, {1, 2});
  EXPECT_TRUE(r.lockTask("a1", "t0", true).granted);
  close(r, after(16));  // nobody has reported: the round goes on while the tick closes
  EXPECT_EQ(r.lockTask("a2", "t0", true).holder, "a1");
  EXPECT_EQ(r.result().failures[0].repaired_by, "");
  EXPECT_FALSE(r.roundReported(2, 14));  // not the round under way
  EXPECT_TRUE(r.roundReported(1, 15));
  EXPECT_FALSE(r.roundReported(1, 15));  // once
  close(r, after(17));
  close(r, after(18));
  EXPECT_TRUE(r.roundOpen());  // a2 still negotiating
  EXPECT_EQ(r.lockTask("a2", "t0", true).holder, "a1");
  EXPECT_TRUE(r.roundReported(2, 15));
  EXPECT_FALSE(r.roundOpen());
  // Tick 19 finds the round over: the survivors repaired it, the locks go, and t_rp is 19 (in
  // lockstep it would be 15 + local_repair_ticks = 18): 19 + 0.5 * 20.
  const TickOutcome t19 = close(r, after(19));
  EXPECT_EQ(r.result().failures[0].repaired_by, "agents");
  EXPECT_EQ(r.result().failures[0].repaired_tick, std::optional<std::uint32_t>(19));
  EXPECT_EQ(r.result().replans_agents, 1);
  EXPECT_EQ(t19.scheduled_failure, std::optional<std::uint32_t>(29));
  EXPECT_TRUE(r.lockTask("a2", "t0", true).granted);
}

TEST(RefereeWall, ARealFaultDuringARoundIsAnnouncedOnceTheRoundIsOverAndADeadAgentIsNotAwaited) {
  const auto m = mission();
  Referee r(m, wall(1), 1);
  run(r, 0, 15, before);  // a0 fails at 15; a1 and a2 are told
  r.roundTold(15, {1, 2});
  close(r, after(16));                               // a2 holds t1 at 16
  EXPECT_TRUE(r.agentLeft(2, FailureCause::Crash));  // and dies mid-round
  EXPECT_TRUE(r.roundOpen());                        // a1 has not reported
  const TickOutcome t17 = close(r, without(after(17), 2));
  EXPECT_FALSE(t17.failed_agent);  // one round at a time
  EXPECT_TRUE(r.roundReported(1, 15));
  EXPECT_FALSE(r.roundOpen());  // a2 is out of the mission: nobody else is awaited
  const TickOutcome t18 = close(r, without(after(18), 2));
  ASSERT_TRUE(t18.failed_agent);
  EXPECT_EQ(*t18.failed_agent, 2);
  EXPECT_EQ(t18.cause, FailureCause::Crash);
  // What a2 held (t1) first, then every unfinished task a1 does not hold, in task order.
  EXPECT_EQ(t18.repair_tasks, (std::vector<int>{1, 0, 3}));
  EXPECT_EQ(r.result().failures[0].repaired_by, "agents");
  EXPECT_EQ(r.result().failures[0].repaired_tick, std::optional<std::uint32_t>(18));
  EXPECT_TRUE(r.roundOpen());  // the fault's own round, for a1 alone (the only live agent)
}

TEST(RefereeWall, OnlyTheAgentsTheNoticeReachedAreAwaited) {
  const auto m = mission();
  Referee r(m, wall(2), 1);
  run(r, 0, 15, before);
  r.roundTold(15, {1});  // a2's notice failed: it does not know of the round
  EXPECT_TRUE(r.roundReported(1, 15));
  EXPECT_FALSE(r.roundOpen());
  // The round was over before tick 16 closed: t_rp = 16, sooner than lockstep's 15 + 3 = 18, and
  // the next failure is drawn at once: 16 + 0.5 * 20.
  const TickOutcome t16 = close(r, after(16));
  EXPECT_EQ(r.result().failures[0].repaired_by, "agents");
  EXPECT_EQ(r.result().failures[0].repaired_tick, std::optional<std::uint32_t>(16));
  EXPECT_EQ(t16.scheduled_failure, std::optional<std::uint32_t>(26));
}

TEST(RefereeWall, APlannerCallDuringARoundIsCreditedAndTheRoundStillEndsByTheReports) {
  const auto m = mission();
  Referee r(m, wall(2), 1);
  run(r, 0, 15, before);
  r.roundTold(15, {1, 2});
  EXPECT_TRUE(r.lockPlanner("a1", true).granted);  // a negotiation failed: requested from tick 15
  EXPECT_EQ(r.replanRequestedTick(), 15u);
  close(r, after(16));
  EXPECT_TRUE(r.planArrived(1, 15, 0));  // real-time: effective on arrival
  const TickOutcome t17 = close(r, after(17));
  EXPECT_TRUE(t17.replan_delivered);
  // t_rp is the plan's arrival (17): 17 + 0.5 * 20, whatever the round's reports.
  EXPECT_EQ(t17.scheduled_failure, std::optional<std::uint32_t>(27));
  EXPECT_EQ(r.result().failures[0].repaired_by, "planner");
  EXPECT_FALSE(r.result().failures[0].repaired_tick);
  EXPECT_TRUE(r.roundOpen());
}

TEST(RefereeWall, InLockstepNoRoundIsKeptOpen) {
  const auto m = mission();
  Referee r(m, config(1), 1);
  run(r, 0, 15, before);
  EXPECT_FALSE(r.roundOpen());  // the clock held tick 16 until the round was over
  EXPECT_FALSE(r.roundReported(1, 15));
  close(r, after(16));
  EXPECT_EQ(r.result().failures[0].repaired_by, "agents");
  EXPECT_FALSE(r.result().failures[0].repaired_tick);
}

// motion: navigation: a task a robot could not reach is announced like a partial failure (kind
// blocked, cause navigation) at the next tick with no round open, to everybody, the robot staying.
TEST(RefereeNavigation, ATaskARobotCouldNotReachIsAnnouncedOnceTheRoundIsOverAndRepairedByTheOthers) {
  const auto m = mission();
  Referee r(m, wall(1), 1);
  run(r, 0, 15, before);  // a0 fails at 15; its round is open
  r.roundTold(15, {1, 2});
  close(r, after(16));                    // a2 holds t1 at 16
  EXPECT_TRUE(r.taskBlocked(2, 1, 17));   // a2's goal at t1 was aborted
  EXPECT_FALSE(r.taskBlocked(2, 1, 17));  // the same report again (message loss): taken once
  EXPECT_FALSE(r.taskBlocked(0, 3, 17));  // a0 is out of the mission
  EXPECT_FALSE(r.taskBlocked(1, 9, 17));  // no such task
  const std::vector<AgentReport> dropped = {report(1, 17, {0, 0}, {2}), report(2, 17, {100, 0}, {})};
  EXPECT_FALSE(close(r, dropped).failed_agent);  // the round of tick 15 goes on
  r.roundReported(1, 15);
  r.roundReported(2, 15);
  const TickOutcome t18 = close(r, {report(1, 18, {0, 0}, {2}), report(2, 18, {100, 0}, {})});
  ASSERT_TRUE(t18.failed_agent);
  EXPECT_EQ(*t18.failed_agent, 2);
  EXPECT_EQ(t18.kind, FailureExtent::Blocked);
  EXPECT_EQ(t18.cause, FailureCause::Navigation);
  EXPECT_EQ(t18.repair_tasks, std::vector<int>{1});
  EXPECT_TRUE(t18.namesTasks());
  EXPECT_FALSE(r.world().broken(2));  // the robot stays
  ASSERT_EQ(r.result().failures.size(), 2u);
  EXPECT_EQ(r.result().failures[1].kind, FailureExtent::Blocked);
  EXPECT_EQ(r.result().failures[1].detected_tick, 17u);  // found while tick 17 was being collected
  // a1 wins t1 in the round; nobody called the planner: repaired by the agents.
  r.roundReported(1, 18);
  r.roundReported(2, 18);
  close(r, {report(1, 19, {0, 0}, {2, 1}), report(2, 19, {100, 0}, {})});
  EXPECT_EQ(r.result().failures[1].repaired_by, "agents");
}

TEST(RefereeNavigation, ABlockedTaskAnotherRobotHoldsByThenIsNotAnnounced) {
  const auto m = mission();
  Referee r(m, wall(0), 1);
  close(r, before(0));
  EXPECT_TRUE(r.taskBlocked(0, 0, 1));  // a0 cannot reach t0; a re-plan gives it to a2 meanwhile
  EXPECT_FALSE(
      close(r, {report(0, 1, {0, 0}, {1}), report(1, 1, {0, 0}, {2}), report(2, 1, {0, 0}, {0})}).failed_agent);
  EXPECT_TRUE(r.result().failures.empty());
}

TEST(RefereeNavigation, ABlockedTaskNoOtherLiveRobotCanDoEndsTheMissionSayingWhy) {
  const auto m = mission();
  Referee r(m, wall(0), 1);
  close(r, before(0));
  EXPECT_TRUE(r.taskBlocked(1, 2, 1));  // t2 needs d: only a1 has it
  const TickOutcome t1 = close(r, {report(0, 1, {0, 0}, {0, 1}), report(1, 1, {0, 0}, {}), report(2, 1, {0, 0}, {})});
  EXPECT_TRUE(t1.finished);
  EXPECT_EQ(t1.aborted, "no live agent other than a1 can take t2, which its navigation could not reach");
}

// A task every able robot found unreachable cannot be placed by anyone: the mission ends saying so
// (rather than ticking on with the task held by nobody). A robot that finds the same task blocked
// again later (a re-plan gave it back) is taken again.
TEST(RefereeNavigation, ATaskEveryAbleRobotFoundBlockedEndsTheMissionAndARepeatedBlockCountsAgain) {
  const auto m = mission();
  Referee r(m, wall(0), 1);
  close(r, before(0));
  EXPECT_TRUE(r.taskBlocked(0, 3, 1));  // t3 needs c: a0, a1 and a2 have it
  const TickOutcome t1 = close(r, {report(0, 1, {0, 0}, {0, 1}), report(1, 1, {0, 0}, {2}), report(2, 1, {0, 0}, {})});
  ASSERT_TRUE(t1.failed_agent);  // announced: the others negotiate t3
  r.roundReported(1, 1);
  r.roundReported(2, 1);
  r.roundReported(0, 1);
  EXPECT_TRUE(r.taskBlocked(1, 3, 2));
  EXPECT_TRUE(r.taskBlocked(0, 3, 2));  // a re-plan gave it back to a0, blocked again: a new report
  close(r, {report(0, 2, {0, 0}, {0, 1}), report(1, 2, {0, 0}, {2}), report(2, 2, {0, 0}, {})});
  // Two announcements to come (a1's, a0's second); a2 has not blocked t3: not yet the end.
  EXPECT_FALSE(r.result().failures.empty());
  EXPECT_TRUE(r.taskBlocked(2, 3, 3));
  TickOutcome out;
  for (std::uint32_t t = 3; t < 12 && !out.finished; ++t) {
    for (int a = 0; a < 3; ++a) r.roundReported(a, t - 1);
    out = close(r, {report(0, t, {0, 0}, {0, 1}), report(1, t, {0, 0}, {2}), report(2, t, {0, 0}, {})});
  }
  ASSERT_TRUE(out.finished);
  EXPECT_EQ(out.aborted, "every live agent that can take t3 found it unreachable");
}
