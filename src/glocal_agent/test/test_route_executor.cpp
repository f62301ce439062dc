#include <gtest/gtest.h>

#include "glocal_agent/route_executor.h"
#include "test_worlds.h"

using namespace glocal_agent;

namespace {
glocal::Mission lineMission() { return glocal_test::oneRobotLine("line"); }
}  // namespace

TEST(RouteExecutor, TravelsThenWorksTickByTick) {
  const auto m = lineMission();
  RouteExecutor ex(m, {0, 0});
  ex.setRoute({0, 1});
  EXPECT_TRUE(ex.advance(1.0).empty());
  EXPECT_DOUBLE_EQ(ex.position().x, 10.0);
  EXPECT_TRUE(ex.advance(1.0).empty());
  // tick 3: 0.5 s to arrive, 0.5 s of work
  EXPECT_TRUE(ex.advance(1.0).empty());
  EXPECT_DOUBLE_EQ(ex.position().x, 25.0);
  EXPECT_DOUBLE_EQ(ex.workDone(), 0.5);
  EXPECT_TRUE(ex.advance(1.0).empty());
  EXPECT_TRUE(ex.advance(1.0).empty());
  // tick 6: 0.5 s work finishes t0, 0.5 s travel of 1 s to t1
  EXPECT_EQ(ex.advance(1.0), std::vector<int>{0});
  EXPECT_EQ(ex.advance(1.0), std::vector<int>{1});  // arrives, zero-duration task done
  EXPECT_TRUE(ex.empty());
}

TEST(RouteExecutor, CompletesSeveralTasksInOneLongTick) {
  const auto m = lineMission();
  RouteExecutor ex(m, {0, 0});
  ex.setRoute({0, 1});
  EXPECT_EQ(ex.advance(100.0), (std::vector<int>{0, 1}));
}

TEST(RouteExecutor, CheapestInsertionAndCompletedDropped) {
  const auto m = lineMission();
  RouteExecutor ex(m, {0, 0});
  ex.setRoute({0, 2});
  ex.insertCheapest(1);  // on the way: between t0 and t2? t0->t1->t2 costs 10 + 53.1 vs t0->t2 47.2
  EXPECT_EQ(std::vector<int>(ex.route().begin(), ex.route().end()), (std::vector<int>{0, 1, 2}));
  ex.insertCheapest(1);  // already there
  EXPECT_EQ(ex.route().size(), 3u);
  ex.dropCompleted({false, true, false});
  EXPECT_EQ(std::vector<int>(ex.route().begin(), ex.route().end()), (std::vector<int>{0, 2}));
}

TEST(RouteExecutor, NeverInsertsBeforeATaskInProgress) {
  const auto m = lineMission();
  RouteExecutor ex(m, {20, 0});
  ex.setRoute({0});
  ex.advance(0.6);  // arrives after 0.5 s, works 0.1 s
  ASSERT_GT(ex.workDone(), 0.0);
  ex.insertCheapest(2);
  EXPECT_EQ(ex.route().front(), 0);
}
