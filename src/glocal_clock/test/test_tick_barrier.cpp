#include <gtest/gtest.h>

#include "glocal_clock/tick_barrier.h"

using glocal_clock::TickBarrier;
using R = TickBarrier::Result;

TEST(TickBarrier, WaitsForEveryoneReadyThenEveryTick) {
  TickBarrier b({"a", "b", "environment"});
  EXPECT_EQ(b.report("a", 0, false), R::Ignored);  // not started
  EXPECT_EQ(b.ready("a"), R::Waiting);
  EXPECT_EQ(b.ready("b"), R::Waiting);
  EXPECT_EQ(b.ready("x"), R::Ignored);
  EXPECT_EQ(b.ready("environment"), R::Complete);
  b.start();
  EXPECT_EQ(b.report("a", 0, false), R::Waiting);
  EXPECT_EQ(b.report("a", 0, false), R::Ignored);  // twice
  EXPECT_EQ(b.report("b", 1, false), R::Ignored);  // future tick
  EXPECT_EQ(b.report("b", 0, false), R::Waiting);
  EXPECT_EQ(b.outstanding(), (std::set<std::string>{"environment"}));
  EXPECT_EQ(b.report("environment", 0, false), R::Complete);
  EXPECT_EQ(b.currentTick(), 1u);
  EXPECT_EQ(b.report("a", 0, false), R::Ignored);  // stale
}

TEST(TickBarrier, DoesNotAdvanceWhileOneParticipantIsNegotiating) {
  TickBarrier b({"a", "b", "environment"});
  b.start();
  EXPECT_EQ(b.report("environment", 0, false), R::Waiting);
  EXPECT_EQ(b.report("a", 0, false), R::Waiting);
  // b is negotiating and has not reported: however many other reports come, no advance.
  EXPECT_EQ(b.report("a", 0, false), R::Ignored);
  EXPECT_EQ(b.report("environment", 0, false), R::Ignored);
  EXPECT_EQ(b.currentTick(), 0u);
  EXPECT_EQ(b.report("b", 0, false), R::Complete);
}

TEST(TickBarrier, LeavingParticipantIsNoLongerAwaited) {
  TickBarrier b({"a", "b", "environment"});
  b.start();
  b.report("a", 0, false);
  b.report("environment", 0, false);
  EXPECT_EQ(b.report("b", 0, true), R::Complete);  // b broke during tick 0
  EXPECT_EQ(b.participants().count("b"), 0u);
  b.report("a", 1, false);
  EXPECT_EQ(b.report("b", 1, false), R::Ignored);
  EXPECT_EQ(b.report("environment", 1, false), R::Complete);
  EXPECT_EQ(b.currentTick(), 2u);
}

TEST(TickBarrier, DeadParticipantReportedGoneInAnyTick) {
  // The environment reports a crashed agent gone with the tick it was collecting, which may lag
  // or lead the barrier's; and the agent may already have reported the current tick.
  TickBarrier b({"a", "b", "c", "environment"});
  b.start();
  b.report("a", 0, false);
  b.report("environment", 0, false);
  b.report("c", 0, false);
  EXPECT_EQ(b.report("b", 7, true), R::Complete);  // b died while the clock waited for it
  EXPECT_EQ(b.currentTick(), 1u);
  b.report("a", 1, false);
  b.report("c", 1, false);             // c has reported tick 1, then dies
  EXPECT_EQ(b.report("c", 0, true), R::Waiting);
  EXPECT_EQ(b.outstanding(), std::set<std::string>{"environment"});
  EXPECT_EQ(b.report("environment", 1, false), R::Complete);
  EXPECT_EQ(b.report("c", 2, true), R::Ignored);  // gone already
  EXPECT_EQ(b.participants(), (std::set<std::string>{"a", "environment"}));
}

TEST(TickBarrier, RejectsBadParticipantLists) {
  EXPECT_THROW(TickBarrier({}), std::invalid_argument);
  EXPECT_THROW(TickBarrier({"a", "a"}), std::invalid_argument);
}

TEST(TickBarrier, ObserversGateTickZeroButNeverATick) {
  TickBarrier b({"a", "environment"}, {"checker"});
  EXPECT_EQ(b.ready("a"), R::Waiting);
  EXPECT_EQ(b.ready("environment"), R::Waiting);  // the observer is not there yet
  EXPECT_EQ(b.outstanding(), std::set<std::string>{"checker"});
  EXPECT_EQ(b.ready("checker"), R::Complete);
  b.start();
  b.report("a", 0, false);
  EXPECT_EQ(b.report("environment", 0, false), R::Complete);  // no report awaited from the observer
  EXPECT_EQ(b.report("checker", 1, false), R::Ignored);
  EXPECT_TRUE(b.outstanding().count("checker") == 0);
}

TEST(TickBarrier, ObserverListsAreChecked) {
  EXPECT_THROW(TickBarrier({"a"}, {"o", "o"}), std::invalid_argument);
  EXPECT_THROW(TickBarrier({"a"}, {"a"}), std::invalid_argument);
}

TEST(TickBarrier, ParticipantDeadBeforeTickZeroIsNoLongerAwaitedForReady) {
  TickBarrier b({"a", "b", "environment"});
  EXPECT_EQ(b.ready("a"), R::Waiting);
  EXPECT_EQ(b.report("b", 0, false), R::Ignored);  // an UPDATE before the start means nothing
  EXPECT_EQ(b.report("b", 0, true), R::Waiting);   // b died; the environment is not ready yet
  EXPECT_EQ(b.ready("environment"), R::Complete);
  b.start();
  EXPECT_EQ(b.participants(), (std::set<std::string>{"a", "environment"}));
  TickBarrier c({"a", "b"});
  c.ready("a");
  EXPECT_EQ(c.report("b", 0, true), R::Complete);  // the last one missing left
}
