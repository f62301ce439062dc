// Crash and hang detection (LivenessMonitor): the verdicts worked out by hand from the links and
// heartbeats each test feeds in (timeout 5 s).
#include <gtest/gtest.h>

#include "glocal_environment/liveness_monitor.h"

using glocal_environment::FailureCause;
using glocal_environment::LivenessMonitor;

TEST(LivenessMonitor, NobodyIsJudgedBeforeTheStartButTheLinksAreRecorded) {
  LivenessMonitor m(3, 5.0, 0.0);
  EXPECT_EQ(m.neverLinked(), (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(m.check({false, false, false}, {false, false, false}, false, 100.0).empty());
  EXPECT_TRUE(m.check({true, true, false}, {false, false, false}, false, 101.0).empty());
  EXPECT_EQ(m.neverLinked(), std::vector<int>{2});
  EXPECT_TRUE(m.check({false, true, true}, {false, false, false}, false, 102.0).empty());  // a0 dropped: not judged
  EXPECT_TRUE(m.neverLinked().empty());
  LivenessMonitor respawned(3, 5.0, 0.0);  // a respawned environment: agent 1 is out (its process is dead)
  respawned.check({true, false, false}, {false, true, false}, false, 0.1);
  EXPECT_EQ(respawned.neverLinked({false, true, false}), std::vector<int>{2});
}

TEST(LivenessMonitor, ADroppedLinkIsACrashAndSilenceIsAHang) {
  LivenessMonitor m(3, 5.0, 0.0);
  m.check({true, true, true}, {false, false, false}, false, 1.0);
  m.restart(10.0);
  m.heartbeat(0, 14.0);
  m.heartbeat(2, 15.0);
  // At 15.4 a0's link is down once: not yet a crash (a shutdown may be under way).
  EXPECT_TRUE(m.check({false, true, true}, {false, false, false}, true, 14.9).empty());
  // At 15.5: a0's link is down a second time in a row; a1 has been silent 5.5 s (> 5); a2 beat
  // 0.5 s ago.
  const auto v = m.check({false, true, true}, {false, false, false}, true, 15.5);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].agent, 0);
  EXPECT_EQ(v[0].cause, FailureCause::Crash);
  EXPECT_EQ(v[0].why, "its connection dropped");
  EXPECT_EQ(v[1].agent, 1);
  EXPECT_EQ(v[1].cause, FailureCause::Hang);
  EXPECT_EQ(v[1].why, "no heartbeat for 5.5 s");
}

TEST(LivenessMonitor, ALinkDownOnceAndBackUpIsNoCrash) {
  LivenessMonitor m(1, 5.0, 0.0);
  m.check({true}, {false}, false, 0.0);
  m.restart(1.0);
  EXPECT_TRUE(m.check({false}, {false}, true, 1.1).empty());
  EXPECT_TRUE(m.check({true}, {false}, true, 1.2).empty());
  EXPECT_TRUE(m.check({false}, {false}, true, 1.3).empty());  // the count starts again
  EXPECT_EQ(m.check({false}, {false}, true, 1.4).size(), 1u);
}

TEST(LivenessMonitor, SilenceUpToTheTimeoutAndAgentsAlreadyOutAreNotFailures) {
  LivenessMonitor m(2, 5.0, 0.0);
  m.check({true, true}, {false, false}, false, 0.0);
  m.restart(10.0);
  EXPECT_TRUE(m.check({true, true}, {false, false}, true, 15.0).empty());  // exactly 5 s: not yet
  EXPECT_TRUE(m.check({false, false}, {true, true}, true, 30.0).empty());  // both out already
  m.heartbeat(7, 30.0);                                                    // not an agent of the mission: ignored
}
