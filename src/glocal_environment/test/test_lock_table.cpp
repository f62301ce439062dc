#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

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

TEST(LockTable, ExactlyOneWinnerAmongConcurrentContenders) {
  // Eight threads race for the same 2000 task locks and the planner lock at the same moment:
  // every lock has exactly one holder, and that holder is the one the table reports.
  constexpr int kThreads = 8, kTasks = 2000;
  LockTable locks;
  std::vector<std::vector<int>> won(kThreads, std::vector<int>(kTasks, 0));
  std::vector<int> planner(kThreads, 0);
  std::atomic<int> waiting{kThreads};
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k) {
    threads.emplace_back([&, k] {
      const std::string me = "agent_" + std::to_string(k);
      waiting.fetch_sub(1);
      while (waiting.load() > 0) std::this_thread::yield();  // start together (test only)
      for (int t = 0; t < kTasks; ++t) won[k][t] = locks.acquireTask(me, "t" + std::to_string(t)).granted;
      planner[k] = locks.acquirePlanner(me).granted;
    });
  }
  for (auto& t : threads) t.join();
  for (int t = 0; t < kTasks; ++t) {
    int holders = 0, holder = -1;
    for (int k = 0; k < kThreads; ++k) {
      holders += won[k][t];
      if (won[k][t]) holder = k;
    }
    ASSERT_EQ(holders, 1) << "task t" << t;
    EXPECT_EQ(locks.acquireTask("x", "t" + std::to_string(t)).holder, "agent_" + std::to_string(holder));
  }
  int planner_holders = 0;
  for (int k = 0; k < kThreads; ++k) planner_holders += planner[k];
  EXPECT_EQ(planner_holders, 1);
}

TEST(LockTable, FailedAgentReleasesItsTaskLocksOnly) {
  LockTable locks;
  locks.acquireTask("a", "t1");
  locks.acquireTask("a", "t3");
  locks.acquireTask("b", "t2");
  locks.acquirePlanner("a");
  EXPECT_EQ(locks.releaseTasksOf("a"), (std::vector<std::string>{"t1", "t3"}));
  EXPECT_TRUE(locks.acquireTask("c", "t1").granted);   // free for a survivor
  EXPECT_EQ(locks.acquireTask("c", "t2").holder, "b");  // others' locks untouched
  EXPECT_EQ(locks.plannerHolder(), "a");                 // until its plan arrives
  EXPECT_TRUE(locks.releaseTasksOf("nobody").empty());
}
