// The environment's rules (Referee) on a small analytic world. Every expected tick is worked out
// by hand from eq. 5: t_f = t_rp + randint(ceil(low * m_D), floor(high * m_D)), m_D = the longest
// remaining route of a live agent [s] / tick_s. With low = high = 0.5 the draw has one value, so
// the failure tick is exact and names t_rp and m_D unambiguously.
#include <gtest/gtest.h>

#include <set>

#include "glocal_environment/referee.h"
#include "referee_fixtures.h"

using namespace glocal_environment;

using namespace glocal_environment::fixtures;

TEST(Referee, FirstFailureTickIsEquationFiveFromTickZero) {
  const auto m = mission();
  Referee r(m, config(1), 1);
  const TickOutcome first = close(r, before(0));
  ASSERT_TRUE(first.scheduled_failure);
  EXPECT_EQ(*first.scheduled_failure, 15u);  // t_rp 0 + 0.5 * m_D 30
  EXPECT_EQ(run(r, 1, 14, before), std::nullopt);
  const auto failure = run(r, 15, 15, before);
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->first, 15u);
  EXPECT_EQ(failure->second, 0);  // the only agent whose loss leaves the mission feasible
}

TEST(Referee, MissionDurationIsConvertedFromSecondsToTicks) {
  const auto m = mission();
  Referee r(m, config(1, /*tick_s=*/2.0), 1);
  // m_D = 30 s / 2 s = 15 ticks; ceil(0.5 * 15) = 8.
  EXPECT_EQ(close(r, before(0)).scheduled_failure, std::optional<std::uint32_t>(8));
}

TEST(Referee, AfterALocalRepairTheNextFailureCountsFromFailurePlusLocalRepairTicks) {
  const auto m = mission();
  Referee r(m, config(2), 1);
  run(r, 0, 15, before);  // a0 fails at 15
  ASSERT_EQ(r.result().failures.size(), 1u);
  // The tasks it leaves (in the result file): its allocation in its state of tick 15, t0 then t1.
  EXPECT_EQ(r.result().failures[0].tasks, (std::vector<int>{0, 1}));
  // Nobody called the planner during the round: closing tick 16 credits the survivors.
  const TickOutcome t16 = close(r, after(16));
  EXPECT_EQ(r.result().failures[0].repaired_by, "agents");
  EXPECT_EQ(r.result().replans_agents, 1);
  EXPECT_EQ(r.result().replans_planner, 0);
  EXPECT_FALSE(t16.scheduled_failure);
  EXPECT_FALSE(close(r, after(17)).scheduled_failure);
  // t_rp = 15 + 3 = 18, m_D = 20 ticks from tick 18's states: 18 + 10.
  EXPECT_EQ(close(r, after(18)).scheduled_failure, std::optional<std::uint32_t>(28));
  EXPECT_EQ(r.nextFailureTick(), std::optional<std::uint32_t>(28));
}

// An agent lost before tick 0 closes (killed at start-up) under the planner approach: the re-plan
// is requested at tick 0, not at a tick that has not been.
TEST(Referee, APlannerLockBeforeTheFirstClosedTickRequestsTickZero) {
  const auto m = mission();
  Referee r(m, config(1), 1);
  EXPECT_TRUE(r.lockPlanner("a1", true).granted);
  EXPECT_TRUE(r.replanPending());
  EXPECT_EQ(r.replanRequestedTick(), 0u);
}

TEST(Referee, AfterAGlobalReplanTheNextFailureCountsFromThePlansArrival) {
  const auto m = mission();
  Referee r(m, config(2), 1);
  run(r, 0, 15, before);  // a0 fails at 15
  const LockResult lock = r.lockPlanner("a1", true);
  EXPECT_TRUE(lock.granted);
  EXPECT_TRUE(r.replanPending());
  EXPECT_EQ(r.replanRequestedTick(), 15u);  // the last closed tick
  EXPECT_EQ(r.result().failures[0].repaired_by, "planner");
  EXPECT_EQ(r.result().replans_planner, 1);
  // A second survivor racing for the planner gets "held" and starts no second re-plan.
  const LockResult second = r.lockPlanner("a2", true);
  EXPECT_FALSE(second.granted);
  EXPECT_EQ(second.holder, "a1");
  EXPECT_EQ(r.result().replans_planner, 1);

  for (std::uint32_t t = 16; t <= 19; ++t) EXPECT_FALSE(close(r, after(t)).scheduled_failure);
  EXPECT_EQ(r.result().replans_agents, 0);  // a planner repair is not also a local one
  // Deterministic model: tick 15 + 5 = 20 is not closed before the plan is there.
  for (auto& rep : after(20)) r.acceptReport(rep);
  EXPECT_FALSE(r.tickReady());
  EXPECT_FALSE(r.planArrived(0, 15, 20));  // the initial plan answers nothing
  EXPECT_FALSE(r.planArrived(2, 14, 20));  // a plan for another request
  EXPECT_FALSE(r.tickReady());
  EXPECT_TRUE(r.planArrived(1, 15, 20));
  ASSERT_TRUE(r.tickReady());
  EXPECT_TRUE(r.locks().plannerLocked());  // held until the plan takes effect
  const TickOutcome t20 = r.closeTick();
  EXPECT_TRUE(t20.replan_delivered);
  EXPECT_FALSE(r.replanPending());
  EXPECT_FALSE(r.locks().plannerLocked());
  // The timeline's re-plan: requested at the end of tick 15, in effect from tick 20.
  ASSERT_EQ(r.result().replan_intervals.size(), 1u);
  EXPECT_EQ(r.result().replan_intervals[0].requested_tick, 15u);
  EXPECT_EQ(r.result().replan_intervals[0].effective_tick, 20u);
  // t_rp = 20 (arrival), m_D = 20 ticks: 20 + 10.
  EXPECT_EQ(t20.scheduled_failure, std::optional<std::uint32_t>(30));
}

TEST(Referee, RealTimeModelNeverHoldsTheTickForThePlan) {
  const auto m = mission();
  auto c = config(1);
  c.replan_model = glocal::ReplanModel::Realtime;
  Referee r(m, c, 1);
  close(r, before(0));
  r.lockPlanner("a0", true);  // requested at tick 0
  for (std::uint32_t t = 1; t <= 12; ++t) close(r, before(t));  // far past 0 + 5: still ticking
  EXPECT_TRUE(r.replanPending());
  EXPECT_TRUE(r.planArrived(1, 0, 0));  // effective 0 = on arrival
  EXPECT_TRUE(close(r, before(13)).replan_delivered);
  EXPECT_FALSE(r.replanPending());
}

TEST(Referee, FailureDueDuringAPendingReplanWaitsForThePlan) {
  const auto m = mission();
  auto c = config(1);
  c.replan_ticks = 20;
  Referee r(m, c, 1);
  run(r, 0, 10, before);  // failure scheduled at 15
  r.lockPlanner("a1", true);  // requested at 10, due at 30
  EXPECT_EQ(run(r, 11, 29, before), std::nullopt);  // 15 comes and goes: no failure
  for (auto& rep : before(30)) r.acceptReport(rep);
  r.planArrived(1, 10, 30);
  const TickOutcome t30 = r.closeTick();
  EXPECT_TRUE(t30.replan_delivered);
  EXPECT_FALSE(t30.failed_agent);
  // Re-drawn from the plan's arrival: 30 + 15.
  EXPECT_EQ(t30.scheduled_failure, std::optional<std::uint32_t>(45));
  EXPECT_EQ(run(r, 31, 44, before), std::nullopt);
  EXPECT_EQ(run(r, 45, 45, before), std::make_optional(std::make_pair(45u, 0)));
}

TEST(Referee, BarrierWaitsForEveryLiveAgentOnlyAndIgnoresStaleOrBrokenStates) {
  const auto m = mission();
  Referee r(m, config(1), 1);
  auto states = before(0);
  EXPECT_TRUE(r.acceptReport(states[0]));
  EXPECT_TRUE(r.acceptReport(states[1]));
  EXPECT_FALSE(r.tickReady());
  EXPECT_EQ(r.missingReports(), std::vector<int>{2});
  EXPECT_FALSE(r.acceptReport(report(2, 1, {0, 0}, {})));  // a state of another tick
  EXPECT_FALSE(r.tickReady());
  EXPECT_TRUE(r.acceptReport(states[2]));
  EXPECT_TRUE(r.tickReady());
  r.closeTick();
  run(r, 1, 15, before);  // a0 breaks at 15
  EXPECT_FALSE(r.acceptReport(report(0, 16, {0, 0}, {0, 1})));  // a broken agent no longer counts
  for (auto& rep : after(16)) r.acceptReport(rep);
  EXPECT_TRUE(r.tickReady());  // without a0
}

TEST(Referee, TaskLocksLastOneTickAndAreExclusive) {
  const auto m = mission();
  Referee r(m, config(0), 1);
  EXPECT_TRUE(r.lockTask("a1", "t0", true).granted);
  const LockResult held = r.lockTask("a2", "t0", true);
  EXPECT_FALSE(held.granted);
  EXPECT_EQ(held.holder, "a1");
  EXPECT_TRUE(r.lockTask("a2", "t1", true).granted);  // another task: independent
  close(r, before(0));
  EXPECT_TRUE(r.lockTask("a2", "t0", true).granted);  // the round is over: free again
}

TEST(Referee, PlannerLockCanBeReleasedByItsHolderOnly) {
  const auto m = mission();
  Referee r(m, config(0), 1);
  EXPECT_TRUE(r.lockPlanner("a1", true).granted);
  EXPECT_FALSE(r.lockPlanner("a2", false).granted);
  EXPECT_TRUE(r.locks().plannerLocked());
  EXPECT_TRUE(r.lockPlanner("a1", false).granted);
  EXPECT_FALSE(r.locks().plannerLocked());
}

TEST(Referee, VictimIsAlwaysAnExecutingAgentWhoseLossKeepsTheMissionFeasible) {
  const auto m = mission();
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Referee r(m, config(1), seed);
    const auto failure = run(r, 0, 15, before);
    ASSERT_TRUE(failure);
    EXPECT_EQ(failure->second, 0) << "seed " << seed;
  }
}

TEST(Referee, VictimIsDrawnAmongAllCandidates) {
  // a1 takes t3 as well and a2 gets d-free work, so a0 and a2 are candidates (a1 still is not).
  const auto m = mission();
  std::set<int> victims;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Referee r(m, config(1), seed);
    auto states = [](std::uint32_t t) {
      return std::vector<AgentReport>{report(0, t, {0, 0}, {0, 1}), report(1, t, {0, 0}, {2}),
                                      report(2, t, {0, 0}, {3})};
    };
    for (std::uint32_t t = 0; t <= 15; ++t) {
      const TickOutcome out = close(r, states(t));
      if (out.failed_agent) victims.insert(*out.failed_agent);
    }
  }
  EXPECT_EQ(victims, (std::set<int>{0, 2}));
}

TEST(Referee, MissionEndsAtTheLastCompletionWithoutAnotherFailure) {
  const auto m = mission();
  Referee r(m, config(1), 1);
  close(r, {report(0, 0, {0, 0}, {1}, {0}), report(1, 0, {0, 0}, {2}), report(2, 0, {0, 0}, {}, {3})});
  const TickOutcome end = close(r, {report(0, 1, {300, 0}, {}, {1}), report(1, 1, {0, 200}, {}, {2}),
                                    report(2, 1, {0, 0}, {})});
  EXPECT_TRUE(end.finished);
  EXPECT_FALSE(end.failed_agent);
  EXPECT_EQ(r.result().makespan_ticks, 2u);  // last completion at tick 1
}

TEST(Referee, CompletionWithoutCapabilityIsReported) {
  const auto m = mission();
  Referee r(m, config(0), 1);
  const TickOutcome out = close(r, {report(0, 0, {0, 0}, {}, {2}), report(1, 0, {0, 0}, {2}), report(2, 0, {0, 0}, {})});
  EXPECT_EQ(out.violations, (std::vector<std::pair<int, int>>{{0, 2}}));  // a0 has no d
}
