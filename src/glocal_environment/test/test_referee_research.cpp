// The referee's rules of the research extensions (docs/design.md §11), on the fixture's world
// (referee_fixtures.h: a0 {c} holds t0, t1; a1 {c, d} holds t2, the only task needing d, and is
// the only agent with d; a2 {c} is idle; t3 {c} is held by nobody). With the eq. 5 window pinned
// at 0.5 and m_D = 30 s, the first failure is due at t_rp + 15.
#include <gtest/gtest.h>

#include "glocal_environment/referee.h"
#include "referee_fixtures.h"

using namespace glocal_environment;
using namespace glocal_environment::fixtures;

namespace {
glocal::RunConfig withKind(glocal::FailureKind kind) {
  glocal::RunConfig c = config(1);
  c.failure_kind = kind;
  return c;
}
// As `before`, but a1 also holds t3 (c), which it could lose to a partial failure: a0 and a2 have c.
// a1's route: t3 (5 s), then t2 (15 s) = 20 s; m_D stays 30 s (a0).
std::vector<AgentReport> a1HoldsT3(std::uint32_t t) {
  return {report(0, t, {0, 0}, {0, 1}), report(1, t, {0, 0}, {3, 2}), report(2, t, {0, 0}, {})};
}
// Every task held: a2 has t3 (5 s away), m_D still 30 s (a0).
std::vector<AgentReport> allHeld(std::uint32_t t) {
  return {report(0, t, {0, 0}, {0, 1}), report(1, t, {0, 0}, {2}), report(2, t, {0, 0}, {3})};
}
std::vector<AgentReport> nobodyHolds(std::uint32_t t) {
  return {report(0, t, {0, 0}, {}), report(1, t, {0, 0}, {}), report(2, t, {0, 0}, {})};
}
}  // namespace

TEST(RefereePartial, APartialFailureTakesTheOnlyCapabilityAnotherLiveAgentAlsoHas) {
  const auto m = mission();
  Referee r(m, withKind(glocal::FailureKind::Partial), 1);
  const auto failure = run(r, 0, 20, a1HoldsT3);
  ASSERT_TRUE(failure);
  // Candidates: a0 and a2 have one capability only; a1 could lose c (t3 pending, a0/a2 have c)
  // but not d (nobody else has it, t2 would be lost). So: a1 loses c, t3 is to repair.
  EXPECT_EQ(failure->first, 15u);
  EXPECT_EQ(failure->second, 1);
  const FailureRecord& f = r.result().failures.at(0);
  EXPECT_EQ(f.kind, FailureExtent::Partial);
  EXPECT_EQ(f.capability, 0);
  EXPECT_FALSE(r.world().broken(1)) << "a partial failure leaves the agent in the mission";
  EXPECT_EQ(r.world().capabilities(1), glocal::CapabilityMask{0b10});
  // a1 is still awaited: the tick does not close without its state.
  for (auto rep : a1HoldsT3(16)) {
    if (rep.agent != 1) r.acceptReport(rep);
  }
  EXPECT_FALSE(r.tickReady());
  // a1 completing t3 (needs c) from now on breaks the rules; t2 (d) it still may.
  EXPECT_TRUE(r.acceptReport(report(1, 16, {0, 50}, {2}, {3})));
  const TickOutcome t16 = r.closeTick();
  EXPECT_EQ(t16.violations, (std::vector<std::pair<int, int>>{{1, 3}}));
}

TEST(RefereePartial, TheOutcomeNamesTheLostCapabilityAndTheTasksThatNeedIt) {
  const auto m = mission();
  Referee r(m, withKind(glocal::FailureKind::Partial), 1);
  for (std::uint32_t t = 0; t < 15; ++t) close(r, a1HoldsT3(t));
  const TickOutcome out = close(r, a1HoldsT3(15));
  ASSERT_TRUE(out.failed_agent);
  EXPECT_EQ(out.kind, FailureExtent::Partial);
  EXPECT_EQ(out.capability, 0);
  EXPECT_EQ(out.repair_tasks, std::vector<int>{3});
  EXPECT_EQ(out.cause, FailureCause::Injected);
}

TEST(RefereePartial, PartialWaitsWhileNoCapabilityCanGoAndMixedFallsBackToAFullFailure) {
  const auto m = mission();
  // In `before` nobody can lose a capability (a1's only pending task needs d, which only it has).
  Referee partial(m, withKind(glocal::FailureKind::Partial), 1);
  EXPECT_FALSE(run(partial, 0, 40, before)) << "a partial failure that would make the mission infeasible";
  // Mixed: whichever kind is drawn, the failure comes at tick 15 and is a full one of a0, the
  // only agent whose loss keeps the mission feasible.
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    Referee mixed(m, withKind(glocal::FailureKind::Mixed), seed);
    const auto failure = run(mixed, 0, 20, before);
    ASSERT_TRUE(failure) << "seed " << seed;
    EXPECT_EQ(*failure, std::make_pair(15u, 0));
    EXPECT_EQ(mixed.result().failures.at(0).kind, FailureExtent::Full);
  }
}

TEST(RefereePartial, MixedDrawsBothKinds) {
  const auto m = mission();
  int partial = 0, full = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Referee r(m, withKind(glocal::FailureKind::Mixed), seed);
    ASSERT_TRUE(run(r, 0, 20, a1HoldsT3));
    (r.result().failures.at(0).kind == FailureExtent::Partial ? partial : full) += 1;
  }
  EXPECT_GT(partial, 5);
  EXPECT_GT(full, 5);
}

TEST(RefereeAgents, TickZeroIsAnAllocationRoundOverEveryTaskAndNoFailureIsDrawnBeforeItIsInPlace) {
  const auto m = mission();
  glocal::RunConfig c = config(1);
  c.approach = glocal::Approach::Agents;
  Referee r(m, c, 1);
  const TickOutcome t0 = close(r, nobodyHolds(0));
  EXPECT_TRUE(t0.allocation_round);
  EXPECT_FALSE(t0.failed_agent);
  EXPECT_EQ(t0.repair_tasks, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_FALSE(t0.scheduled_failure) << "m_D of an empty allocation means nothing";
  // Tick 1: every task is in somebody's state: the allocation is in place, t_rp = 1, and eq. 5
  // draws the failure at 1 + 0.5 x 30.
  const TickOutcome t1 = close(r, allHeld(1));
  EXPECT_FALSE(t1.allocation_round);
  ASSERT_TRUE(t1.scheduled_failure);
  EXPECT_EQ(*t1.scheduled_failure, 16u);
  EXPECT_TRUE(r.result().failures.empty()) << "an allocation round is not a failure";
}

TEST(RefereeAgents, WhatARoundLeavesUnplacedIsRetriedUntilTenRoundsInARowPlaceNothing) {
  // t3 (c) has capable, willing agents (a0, a1, a2 at w = 0): replies that keep missing (t_w, the
  // first-replies rules) are retried, each tick, and only ten fruitless rounds in a row give up.
  const auto m = mission();
  glocal::RunConfig c = config(0);
  c.approach = glocal::Approach::Agents;
  Referee r(m, c, 1);
  close(r, nobodyHolds(0));
  for (std::uint32_t t = 1; t <= 10; ++t) {
    const TickOutcome out = close(r, before(t));  // t3 found no winner in the round before
    ASSERT_FALSE(out.finished) << "tick " << t;
    EXPECT_TRUE(out.allocation_round);
    EXPECT_EQ(out.repair_tasks, std::vector<int>{3});
  }
  const TickOutcome t11 = close(r, before(11));
  EXPECT_TRUE(t11.finished);
  EXPECT_NE(t11.aborted.find("t3 in 10 rounds"), std::string::npos) << t11.aborted;
  EXPECT_EQ(r.result().aborted, t11.aborted);
}

TEST(RefereeAgents, ATaskNoLiveAgentWouldTakeAbortsAtOnce) {
  // Every agent with c unwilling (w < 0): nobody will ever take t3.
  const auto m = mission();
  glocal::RunConfig c = config(0);
  c.approach = glocal::Approach::Agents;
  c.willingness = -0.5;
  c.willingness_by_agent = {{"a1", 0.0}};  // a1 has c and d but only a1 is willing ...
  Referee willing(m, c, 1);
  close(willing, nobodyHolds(0));
  EXPECT_FALSE(close(willing, before(1)).finished) << "a1 is capable and willing: retried";
  c.willingness_by_agent = {};
  Referee nobody(m, c, 1);
  const TickOutcome t0 = close(nobody, nobodyHolds(0));  // already the round of tick 0 is hopeless
  EXPECT_TRUE(t0.finished);
  EXPECT_FALSE(t0.allocation_round);
  EXPECT_NE(t0.aborted.find("capable of and willing to take t0"), std::string::npos) << t0.aborted;
}

TEST(RefereeAgents, AnAgentThatDiedAfterWinningIsLeftToItsFaultsRound) {
  const auto m = mission();
  glocal::RunConfig c = config(0);
  c.approach = glocal::Approach::Agents;
  Referee r(m, c, 1);
  close(r, nobodyHolds(0));
  // a2 won t3 in round 0 and died before reporting tick 1: t3 is in nobody's state, but the
  // crash's round (announced at tick 1) re-places it; no allocation round competes with it.
  EXPECT_TRUE(r.agentLeft(2, FailureCause::Crash));
  const TickOutcome t1 = close(r, {report(0, 1, {0, 0}, {0, 1}), report(1, 1, {0, 0}, {2})});
  EXPECT_FALSE(t1.allocation_round);
  ASSERT_TRUE(t1.failed_agent);
  EXPECT_EQ(*t1.failed_agent, 2);
  EXPECT_EQ(t1.repair_tasks, std::vector<int>{3});
}

TEST(RefereeAgents, AFailureRoundThatLeavesATaskUnplacedIsFollowedByAnAllocationRound) {
  const auto m = mission();
  glocal::RunConfig c = config(1);
  c.approach = glocal::Approach::Agents;
  Referee r(m, c, 1);
  close(r, nobodyHolds(0));
  const auto failure = run(r, 1, 20, a1HoldsT3);
  ASSERT_TRUE(failure);
  // a0 is the only executing agent whose loss keeps the mission feasible (a1 alone has d).
  EXPECT_EQ(*failure, std::make_pair(16u, 0));
  // Tick 17: a2 took t0 only; t1 (a0's) is in nobody's state.
  const TickOutcome t17 = close(r, {report(1, 17, {0, 0}, {3, 2}), report(2, 17, {0, 0}, {0})});
  EXPECT_EQ(r.result().failures.at(0).repaired_by, "agents");
  EXPECT_EQ(r.result().replans_planner, 0);
  EXPECT_TRUE(t17.allocation_round);
  EXPECT_EQ(t17.repair_tasks, std::vector<int>{1});
}
