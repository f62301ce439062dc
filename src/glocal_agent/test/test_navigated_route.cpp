// motion: navigation (docs/robots.md): the route driven by the robot's navigation instead of the
// travel model (RouteExecutor::advanceNavigated) and what the agent makes of a goal that failed
// (AgentCore). Every figure is worked out by hand from the mission below.
#include <gtest/gtest.h>

#include "glocal_agent/agent_core.h"
#include "glocal_agent/robot_watch.h"
#include "glocal_agent/route_executor.h"
#include "test_worlds.h"

using namespace glocal_agent;

namespace {
glocal::Mission lineMission() { return glocal_test::oneRobotLine("navigated"); }
NavigationSample at(glocal::Vec2 pose, std::optional<glocal::Vec2> reached = {},
                    std::optional<glocal::Vec2> failed = {}) {
  return NavigationSample{pose, reached, failed};
}
}  // namespace

TEST(NavigatedRoute, TheRobotStandsWhereTfSaysAndWorksOnlyOnceItsGoalThereSucceeded) {
  const auto m = lineMission();
  RouteExecutor ex(m, {0, 0});
  ex.setRoute({0, 1});
  // Driving: the pose is the robot's (not the model's 10 m per second), the goal is t0.
  NavigatedStep s = ex.advanceNavigated(1.0, at({4, 1}));
  EXPECT_EQ(ex.position().x, 4.0);
  EXPECT_EQ(ex.position().y, 1.0);
  ASSERT_TRUE(s.goal);
  EXPECT_EQ(s.goal->x, 25.0);
  EXPECT_TRUE(s.done.empty());
  // Standing on t0's cell without the goal's success is no arrival: no work yet.
  ex.advanceNavigated(1.0, at({25, 0}));
  EXPECT_EQ(ex.workDone(), 0.0);
  // Reached: 1 s of its 3 s per tick, done in the third tick, and the goal moves on to t1.
  ex.advanceNavigated(1.0, at({25, 0}, glocal::Vec2{25, 0}));
  EXPECT_EQ(ex.workDone(), 1.0);
  ex.advanceNavigated(1.0, at({25, 0}, glocal::Vec2{25, 0}));
  s = ex.advanceNavigated(1.0, at({25, 0}, glocal::Vec2{25, 0}));
  EXPECT_EQ(s.done, std::vector<int>{0});
  ASSERT_TRUE(s.goal);
  EXPECT_EQ(s.goal->x, 35.0);
  // t1 takes no time: done the tick its goal succeeds; then nothing to drive to.
  s = ex.advanceNavigated(1.0, at({35, 0}, glocal::Vec2{35, 0}));
  EXPECT_EQ(s.done, std::vector<int>{1});
  EXPECT_FALSE(s.goal);
  EXPECT_TRUE(ex.empty());
}

TEST(NavigatedRoute, AGoalThatFailedDropsItsTaskAsBlockedAndTheNextOneIsPursued) {
  const auto m = lineMission();
  RouteExecutor ex(m, {0, 0});
  ex.setRoute({0, 2});
  const NavigatedStep s = ex.advanceNavigated(1.0, at({5, 0}, std::nullopt, glocal::Vec2{25, 0}));
  EXPECT_EQ(s.blocked, std::vector<int>{0});
  EXPECT_TRUE(s.done.empty());
  ASSERT_TRUE(s.goal);
  EXPECT_EQ(s.goal->y, 40.0);  // t2
  EXPECT_EQ(std::vector<int>(ex.route().begin(), ex.route().end()), std::vector<int>{2});
  // A failure at another place (an old goal's) drops nothing.
  EXPECT_TRUE(ex.advanceNavigated(1.0, at({5, 0}, std::nullopt, glocal::Vec2{35, 0})).blocked.empty());
}

TEST(NavigatedRoute, ARobotWhoseGoalFailedIsUnwillingForThatTaskOnlyAndStaysInTheMission) {
  const auto m = glocal_test::lineMission("core");  // a0 and a1 can do c; t0 and t1 need c
  AgentCore core(m, 0, 1.0, {});
  core.observeWorld(glocal_test::startWorld(m));
  core.offerPlan(PlanView{0, 0, 0, {0, 1}});
  ASSERT_EQ(core.tick(0, at({0, 0})), AgentCore::TickStatus::Done);
  EXPECT_GE(core.replyTo(0).willingness, 0.0);
  core.tick(1, at({2, 0}, std::nullopt, glocal::Vec2{10, 0}));  // t0's goal aborted
  EXPECT_EQ(core.blockedNow(), std::vector<int>{0});
  ASSERT_TRUE(core.goal());
  EXPECT_EQ(core.goal()->x, 90.0);              // on to t1
  EXPECT_LT(core.replyTo(0).willingness, 0.0);  // its replies for t0 are unwilling from now on
  EXPECT_GE(core.replyTo(1).willingness, 0.0);  // not for the others
  core.tick(2, at({3, 0}));
  EXPECT_TRUE(core.blockedNow().empty());  // told once
  EXPECT_LT(core.replyTo(0).willingness, 0.0);
  // The environment's notice of its own blocked task: it stays, and negotiates t0 with the others.
  const std::vector<int> tasks{0};
  EXPECT_EQ(core.onFailure(0, &tasks, -1, /*blocked=*/true), std::vector<int>{0});
  EXPECT_FALSE(core.broken());
}

// RobotWatch: when a robot driven by its navigation has failed; figures by hand, timeout 2 s.
TEST(RobotWatch, GoalFailuresInARowFailTheRobotAndASuccessResetsTheCount) {
  RobotWatch w(3, 2.0);
  w.goalEnded(false, "ABORTED");
  w.goalEnded(false, "ABORTED");
  w.goalEnded(true, "");
  w.goalEnded(false, "ABORTED");
  w.goalEnded(false, "REJECTED");
  EXPECT_FALSE(w.failed());  // two in a row since the success
  w.goalEnded(false, "ABORTED: blocked");
  ASSERT_TRUE(w.failed());
  EXPECT_EQ(*w.failed(), "3 goals in a row failed (the last ABORTED: blocked)");
}

TEST(RobotWatch, ATfPoseNotUpdatedFailsTheRobotGoalOrNot) {
  RobotWatch w(3, 2.0);
  EXPECT_FALSE(w.check(false, 100.0));  // no pose yet: nothing to judge
  w.pose({1, 1}, 10.0, 100.0);
  w.pose({1, 1}, 10.5, 101.0);  // at rest, still updated
  EXPECT_FALSE(w.check(false, 102.9));
  w.pose({1, 1}, 10.5, 102.9);  // the same stamp again: frozen since 101.0
  EXPECT_FALSE(w.check(false, 103.0));
  ASSERT_TRUE(w.check(false, 103.1));  // 2.1 s without a new stamp, no goal under way
  EXPECT_EQ(*w.failed(), "its tf pose has not been updated for 2.0 s");
  w.pose({5, 5}, 11.0, 104.0);
  EXPECT_TRUE(w.check(false, 104.0));  // the verdict stands
}

TEST(RobotWatch, ARobotThatDoesNotMoveWhileItHasAGoalHasFailed) {
  RobotWatch w(3, 2.0);
  w.pose({0, 0}, 1.0, 10.0);
  w.goalSent(11.0);
  for (int k = 1; k <= 20; ++k) w.pose({0.005, 0}, 1.0 + 0.1 * k, 11.0 + 0.1 * k);  // updated, 5 mm off
  EXPECT_FALSE(w.check(true, 12.9));
  EXPECT_FALSE(w.check(false, 13.1));  // standing without a goal (working on site) is fine
  w.pose({0.005, 0}, 3.2, 13.2);
  ASSERT_TRUE(w.check(true, 13.2));  // 2.2 s since the goal, never 1 cm away
  EXPECT_EQ(*w.failed(), "it has not moved for 2.0 s while it had a goal");
  RobotWatch driving(3, 2.0);
  driving.pose({0, 0}, 1.0, 10.0);
  driving.goalSent(10.0);
  for (int k = 1; k <= 40; ++k) driving.pose({0.1 * k, 0}, 1.0 + 0.1 * k, 10.0 + 0.1 * k);
  EXPECT_FALSE(driving.check(true, 14.0));
}

// With destination depots: a robot done with its route drives to its nearest depot, and is there
// once that goal succeeded — where real navigation stops, within its goal tolerance.
TEST(NavigatedRoute, ARobotDoneWithItsRouteDrivesToItsDepotAndArrivesWhenThatGoalSucceeds) {
  glocal::Mission m = lineMission();
  m.depots = {glocal::Vec2{50, 0}, glocal::Vec2{0, 90}};
  RouteExecutor ex(m, {0, 0});
  ex.setRoute({1});
  NavigatedStep s = ex.advanceNavigated(1.0, at({35, 0}, glocal::Vec2{35, 0}), /*to_depot=*/true);
  EXPECT_EQ(s.done, std::vector<int>{1});
  ASSERT_TRUE(s.goal);
  EXPECT_EQ(s.goal->x, 50.0);  // the nearer depot
  EXPECT_FALSE(ex.arrived());
  s = ex.advanceNavigated(1.0, at({49.93, 0.04}, glocal::Vec2{50, 0}), true);
  EXPECT_FALSE(s.goal);
  EXPECT_TRUE(ex.arrived());
  EXPECT_EQ(ex.position().x, 50.0);
}
