#include <gtest/gtest.h>

#include "glocal_clock/tick_barrier.h"

using glocal_clock::TickBarrier;
using R = TickBarrier::Result;
using Names = std::set<std::string>;

TEST(TickBarrier, WaitsForEveryoneReadyThenForTheLeaderEveryTick) {
  TickBarrier b("environment", {"a", "b"});
  EXPECT_EQ(b.report("a", 0, false), R::Ignored);  // not started
  EXPECT_EQ(b.ready("a"), R::Waiting);
  EXPECT_EQ(b.ready("b"), R::Waiting);
  EXPECT_EQ(b.ready("x"), R::Ignored);
  EXPECT_EQ(b.outstanding(), Names{"environment"});
  EXPECT_EQ(b.ready("environment"), R::Complete);
  b.start();
  EXPECT_EQ(b.outstanding(), Names{"environment"});
  EXPECT_EQ(b.report("environment", 1, false), R::Ignored);  // future tick
  EXPECT_EQ(b.report("environment", 0, false), R::Complete);  // no notice in tick 0: no agent awaited
  EXPECT_EQ(b.currentTick(), 1u);
  EXPECT_EQ(b.report("environment", 0, false), R::Ignored);  // stale
  EXPECT_EQ(b.report("a", 1, false), R::Waiting);             // counted, but the leader is missing
  EXPECT_EQ(b.report("a", 1, false), R::Ignored);             // twice
  EXPECT_EQ(b.report("environment", 1, false), R::Complete);
  EXPECT_EQ(b.currentTick(), 2u);
}

TEST(TickBarrier, DoesNotAdvanceWhileANotifiedAgentIsNegotiating) {
  TickBarrier b("environment", {"a", "b", "c"});
  b.start();
  EXPECT_EQ(b.report("environment", 0, false, {"a", "b"}), R::Waiting);
  EXPECT_EQ(b.outstanding(), (Names{"a", "b"}));
  EXPECT_EQ(b.report("a", 0, false), R::Waiting);
  // b is negotiating and has not reported: however many other reports come, no advance.
  EXPECT_EQ(b.report("a", 0, false), R::Ignored);
  EXPECT_EQ(b.report("environment", 0, false), R::Ignored);
  EXPECT_EQ(b.report("c", 0, false), R::Waiting);  // not awaited: changes nothing
  EXPECT_EQ(b.report("b", 1, false), R::Ignored);  // another tick does not count
  EXPECT_EQ(b.currentTick(), 0u);
  EXPECT_EQ(b.outstanding(), Names{"b"});
  EXPECT_EQ(b.report("b", 0, false), R::Complete);
  // The next tick starts afresh: nobody awaited unless named again.
  EXPECT_EQ(b.outstanding(), Names{"environment"});
  EXPECT_EQ(b.report("environment", 1, false), R::Complete);
}

TEST(TickBarrier, AnAgentMayReportBeforeTheLeaderNamesIt) {
  // Different connections: an agent's report can overtake the environment's.
  TickBarrier b("environment", {"a", "b"});
  b.start();
  EXPECT_EQ(b.report("b", 0, false), R::Waiting);
  EXPECT_EQ(b.report("a", 0, false), R::Waiting);
  EXPECT_EQ(b.report("environment", 0, false, {"a", "b"}), R::Complete);
  EXPECT_EQ(b.report("b", 1, false), R::Waiting);
  EXPECT_EQ(b.report("environment", 1, false, {"a", "b"}), R::Waiting);
  EXPECT_EQ(b.outstanding(), Names{"a"});
  EXPECT_EQ(b.report("a", 1, false), R::Complete);
}

TEST(TickBarrier, LeavingParticipantIsNoLongerAwaited) {
  TickBarrier b("environment", {"a", "b"});
  b.start();
  b.report("a", 0, false);
  EXPECT_EQ(b.report("environment", 0, false, {"a", "b"}), R::Waiting);
  EXPECT_EQ(b.report("b", 0, true), R::Complete);  // b broke during tick 0
  EXPECT_EQ(b.participants(), (Names{"a", "environment"}));
  EXPECT_EQ(b.report("b", 1, false), R::Ignored);
  EXPECT_EQ(b.report("environment", 1, false, {"a", "b"}), R::Waiting);  // b is skipped, a is not
  EXPECT_EQ(b.outstanding(), Names{"a"});
  EXPECT_EQ(b.report("a", 1, false), R::Complete);
  EXPECT_EQ(b.currentTick(), 2u);
  EXPECT_EQ(b.report("environment", 2, true), R::Ignored);  // the leader cannot leave
  EXPECT_EQ(b.report("environment", 2, false, {"nobody"}), R::Complete);
}

TEST(TickBarrier, DeadParticipantReportedGoneInAnyTick) {
  // The environment reports a crashed agent gone with the tick it was collecting, which may lag
  // or lead the barrier's; and the agent may already have reported the current tick.
  TickBarrier b("environment", {"a", "b", "c"});
  b.start();
  b.report("a", 0, false);
  b.report("c", 0, false);
  EXPECT_EQ(b.report("environment", 0, false, {"a", "b", "c"}), R::Waiting);
  EXPECT_EQ(b.report("b", 7, true), R::Complete);  // b died while the clock waited for it
  EXPECT_EQ(b.currentTick(), 1u);
  b.report("c", 1, false);  // c has reported tick 1, then dies
  EXPECT_EQ(b.report("c", 0, true), R::Waiting);
  EXPECT_EQ(b.report("environment", 1, false, {"a", "c"}), R::Waiting);
  EXPECT_EQ(b.outstanding(), Names{"a"});
  EXPECT_EQ(b.report("a", 1, false), R::Complete);
  EXPECT_EQ(b.report("c", 2, true), R::Ignored);  // gone already
  EXPECT_EQ(b.participants(), (Names{"a", "environment"}));
}

TEST(TickBarrier, RejectsBadParticipantLists) {
  EXPECT_THROW(TickBarrier("", {"a"}), std::invalid_argument);
  EXPECT_THROW(TickBarrier("e", {"a", "a"}), std::invalid_argument);
  EXPECT_THROW(TickBarrier("e", {"a", "e"}), std::invalid_argument);
  EXPECT_NO_THROW(TickBarrier("e", {}));
}

TEST(TickBarrier, ObserversGateTickZeroButNeverATick) {
  TickBarrier b("environment", {"a"}, {"checker"});
  EXPECT_EQ(b.ready("a"), R::Waiting);
  EXPECT_EQ(b.ready("environment"), R::Waiting);  // the observer is not there yet
  EXPECT_EQ(b.outstanding(), Names{"checker"});
  EXPECT_EQ(b.ready("checker"), R::Complete);
  b.start();
  EXPECT_EQ(b.report("environment", 0, false, {"checker"}), R::Complete);  // never awaited
  EXPECT_EQ(b.report("checker", 1, false), R::Ignored);
  EXPECT_EQ(b.outstanding().count("checker"), 0u);
}

TEST(TickBarrier, ObserverListsAreChecked) {
  EXPECT_THROW(TickBarrier("e", {"a"}, {"o", "o"}), std::invalid_argument);
  EXPECT_THROW(TickBarrier("e", {"a"}, {"a"}), std::invalid_argument);
  EXPECT_THROW(TickBarrier("e", {"a"}, {"e"}), std::invalid_argument);
}

TEST(TickBarrier, ParticipantDeadBeforeTickZeroIsNoLongerAwaitedForReady) {
  TickBarrier b("environment", {"a", "b"});
  EXPECT_EQ(b.ready("a"), R::Waiting);
  EXPECT_EQ(b.report("b", 0, false), R::Ignored);  // an UPDATE before the start means nothing
  EXPECT_EQ(b.report("b", 0, true), R::Waiting);   // b died; the environment is not ready yet
  EXPECT_EQ(b.ready("environment"), R::Complete);
  b.start();
  EXPECT_EQ(b.participants(), (Names{"a", "environment"}));
  TickBarrier c("environment", {"b"});
  c.ready("environment");
  EXPECT_EQ(c.report("b", 0, true), R::Complete);  // the last one missing left
}

TEST(TickBarrier, ARespawnedClockResumesAtTheClosedTickAndWaitsOnlyForWhomItAwaited) {
  TickBarrier b("environment", {"a", "b", "c"});
  // The environment closed tick 7 awaiting a and b; a's report of 7 (latched) is in.
  EXPECT_EQ(b.resume(7, {"a", "b"}), R::Waiting);
  EXPECT_TRUE(b.started());
  EXPECT_EQ(b.currentTick(), 7u);
  EXPECT_EQ(b.outstanding(), (Names{"a", "b"}));
  EXPECT_EQ(b.report("a", 7, false), R::Waiting);
  EXPECT_EQ(b.report("c", 6, false), R::Ignored);  // an older latched report
  EXPECT_EQ(b.ready("c"), R::Ignored);             // a READY latched since the start
  EXPECT_EQ(b.report("b", 7, false), R::Complete);
  EXPECT_EQ(b.currentTick(), 8u);
  EXPECT_EQ(b.outstanding(), Names{"environment"});
}

TEST(TickBarrier, ARespawnedClockWithNobodyAwaitedMovesOnAtOnce) {
  TickBarrier b("environment", {"a"});
  EXPECT_EQ(b.resume(3, {}), R::Complete);
  EXPECT_EQ(b.currentTick(), 4u);
  EXPECT_EQ(b.report("a", 3, false), R::Ignored);  // its latched report of the closed tick
}

// Wall time: the world does not stop for a negotiation. The leader's close alone moves the
// barrier, whomever it names; agents' reports (of a round that outlasts its tick) change nothing.
TEST(TickBarrier, InWallTimeOnlyTheLeadersCloseHoldsATick) {
  TickBarrier b("environment", {"a", "b"}, {}, TickBarrier::Holds::LeaderOnly);
  EXPECT_EQ(b.ready("environment"), R::Waiting);
  EXPECT_EQ(b.ready("a"), R::Waiting);
  EXPECT_EQ(b.ready("b"), R::Complete);  // READY is awaited as in lockstep
  b.start();
  EXPECT_EQ(b.outstanding(), Names{"environment"});
  EXPECT_EQ(b.report("environment", 0, false, {"a", "b"}), R::Complete);  // a and b still negotiating
  EXPECT_EQ(b.currentTick(), 1u);
  EXPECT_EQ(b.report("a", 0, false), R::Ignored);  // their round's end comes ticks later
  EXPECT_EQ(b.outstanding(), Names{"environment"});
  EXPECT_EQ(b.report("environment", 1, false), R::Complete);
  // A respawned clock resumes without waiting for whom the environment's tick_state names.
  TickBarrier resumed("environment", {"a", "b"}, {}, TickBarrier::Holds::LeaderOnly);
  EXPECT_EQ(resumed.resume(7, {"a"}), R::Complete);
  EXPECT_EQ(resumed.currentTick(), 8u);
}
