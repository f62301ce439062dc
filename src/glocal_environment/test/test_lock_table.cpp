#include <gtest/gtest.h>

#include <thread>

#include "glocal_environment/lock_table.h"

using namespace glocal_environment;

TEST(LockTable, OneNegotiatorPerTask) {
  LockTable locks;
  EXPECT_TRUE(locks.acquireTask("a", "t1").granted);
  const LockResult b = locks.acquireTask("b", "t1");
  EXPECT_FALSE(b.granted);
  EXPECT_EQ(b.holder, "a");
  EXPECT_TRUE(locks.acquireTask("a", "t1").granted);  // idempotent for the holder
  EXPECT_TRUE(locks.acquireTask("b", "t2").granted);
  EXPECT_FALSE(locks.releaseTask("b", "t1").granted);
  EXPECT_TRUE(locks.releaseTask("a", "t1").granted);
  EXPECT_TRUE(locks.acquireTask("b", "t1").granted);
  locks.clearTaskLocks();
  EXPECT_TRUE(locks.acquireTask("c", "t1").granted);
}

TEST(LockTable, OnePlannerCallAtATime) {
  LockTable locks;
  EXPECT_TRUE(locks.acquirePlanner("a").granted);
  EXPECT_FALSE(locks.acquirePlanner("b").granted);
  EXPECT_EQ(locks.acquirePlanner("b").holder, "a");
  EXPECT_FALSE(locks.releasePlanner("b").granted);
  locks.plannerDone();
  EXPECT_FALSE(locks.plannerLocked());
  EXPECT_TRUE(locks.acquirePlanner("b").granted);
}

TEST(LockTable, ExactlyOneWinnerAmongManyContenders) {
  // The node serves lock calls one at a time; emulate contenders arriving in every order.
  for (int rotation = 0; rotation < 10; ++rotation) {
    LockTable locks;
    int granted = 0;
    for (int k = 0; k < 10; ++k) granted += locks.acquireTask("agent_" + std::to_string((k + rotation) % 10), "t").granted;
    EXPECT_EQ(granted, 1);
  }
}
