#include <gtest/gtest.h>

#include <cmath>

#include "glocal_core/route_time.h"
#include "glocal_core/routes.h"
#include "test_helpers.h"

using namespace glocal;

TEST(Routes, OpenTourHandComputed) {
  const Mission m = glocal_test::lineWorld(false);
  const PlanningProblem p = initialProblem(m);
  const TravelTable table(p);
  // agent_a: 0 -> t0 (10 m, 1 s) + 5 s work -> t1 (10 m, 1 s) + 0 s  = 7 s
  EXPECT_DOUBLE_EQ(routeTime(p, table, 0, Route{0, 1}), 7.0);
  // agent_b: 100,0 -> t2 (50 m, 5 s) + 10 s = 15 s
  EXPECT_DOUBLE_EQ(routeTime(p, table, 1, Route{2}), 15.0);
  EXPECT_DOUBLE_EQ(makespan(p, table, {{0, 1}, {2}}), 15.0);
  // Order matters: t1 first costs 2 s travel, back 1 s, +5 s = 8 s.
  EXPECT_DOUBLE_EQ(routeTime(p, table, 0, Route{1, 0}), 8.0);
  EXPECT_DOUBLE_EQ(routeTime(p, table, 0, Route{}), 0.0);
}

TEST(Routes, ClosedTourAddsWayHome) {
  const Mission m = glocal_test::lineWorld(true);
  const PlanningProblem p = initialProblem(m);
  const TravelTable table(p);
  // agent_a: 7 s + back from t1 (20 m, 2 s) = 9 s
  EXPECT_DOUBLE_EQ(routeTime(p, table, 0, Route{0, 1}), 9.0);
  // agent_b: 15 s + back 50 m = 20 s
  EXPECT_DOUBLE_EQ(routeTime(p, table, 1, Route{2}), 20.0);
  EXPECT_DOUBLE_EQ(makespan(p, table, {{0, 1}, {2}}), 20.0);
  // agent_b does everything: 100 -> t2 (5 s) +10 -> t1 (sqrt(80^2+50^2)/10) -> t0 (1 s) +5 -> home (9 s)
  const double expected = 5 + 10 + std::hypot(80.0, 50.0) / 10 + 0 + 1 + 5 + 9;
  EXPECT_NEAR(makespan(p, table, {{}, {2, 1, 0}}), expected, 1e-12);
}

TEST(Routes, FeasibilityChecksCapabilityAndCoverage) {
  const Mission m = glocal_test::lineWorld();
  const PlanningProblem p = initialProblem(m);
  EXPECT_TRUE(isFeasible(p, {{0, 1}, {2}}));
  EXPECT_FALSE(isFeasible(p, {{0, 1, 2}, {}}));   // agent_a has no sonar
  EXPECT_FALSE(isFeasible(p, {{0}, {2}}));        // t1 missing
  EXPECT_FALSE(isFeasible(p, {{0, 1}, {2, 1}}));  // t1 twice
}

TEST(RouteTime, RemainingTimeHandComputed) {
  // v_max 5 m/s; from (0, 0): 30 m to t0 (6 s) + 4 s work, 40 m on to t1 (8 s) + 2 s work = 20 s;
  // 3 s of t0's work done: 17 s; the way home from t1 at (30, 40): 50 m = 10 s more.
  glocal::Mission m;
  m.v_max = 5.0;
  m.capabilities = {"c"};
  m.agents = {{"a", {0, 0}, 1}};
  m.tasks = {{"t0", {30, 0}, 0, 4.0}, {"t1", {30, 40}, 0, 2.0}};
  using glocal::WayHome;
  EXPECT_DOUBLE_EQ(glocal::remainingRouteTime_s(m, {0, 0}, {0, 1}, -1, 0.0, WayHome::Excluded, {0, 0}), 20.0);
  EXPECT_DOUBLE_EQ(glocal::remainingRouteTime_s(m, {0, 0}, {0, 1}, 0, 3.0, WayHome::Excluded, {0, 0}), 17.0);
  EXPECT_DOUBLE_EQ(glocal::remainingRouteTime_s(m, {0, 0}, {0, 1}, 0, 3.0, WayHome::Included, {0, 0}), 27.0);
  // Work done counts only for the task in progress, and never beyond its duration.
  EXPECT_DOUBLE_EQ(glocal::remainingRouteTime_s(m, {0, 0}, {0, 1}, 1, 3.0, WayHome::Excluded, {0, 0}), 20.0);
  EXPECT_DOUBLE_EQ(glocal::remainingRouteTime_s(m, {30, 0}, {0}, 0, 9.0, WayHome::Excluded, {0, 0}), 0.0);
  EXPECT_DOUBLE_EQ(glocal::travelTime_s({0, 0}, {30, 40}, 5.0), 10.0);
}

TEST(RouteTime, AnAgentAtItsOwnSpeedEndsAtTheNearestDepot) {
  // Speed 2.5 m/s: 30 m to t0 = 12 s + 4 s work; 40 m to t1 = 16 s + 2 s; the nearest depot from
  // t1 (30, 40) is (0, 40), 30 m = 12 s (the other, (30, 100), is 60 m): 46 s; 3 s of t0 done: 43 s.
  glocal::Mission m;
  m.v_max = 5.0;
  m.capabilities = {"c"};
  m.agents = {{"a", {0, 0}, 1}};
  m.agents[0].speed = 2.5;
  m.tasks = {{"t0", {30, 0}, 0, 4.0}, {"t1", {30, 40}, 0, 2.0}};
  m.depots = {{30, 100}, {0, 40}};
  EXPECT_DOUBLE_EQ(glocal::remainingAgentTime_s(m, 0, {0, 0}, {0, 1}, -1, 0.0), 46.0);
  EXPECT_DOUBLE_EQ(glocal::remainingAgentTime_s(m, 0, {0, 0}, {0, 1}, 0, 3.0), 43.0);
  EXPECT_DOUBLE_EQ(glocal::depotDistance_m(m, {30, 40}), 30.0);
  m.depots.clear();  // no depots: it stays at its last task
  EXPECT_DOUBLE_EQ(glocal::remainingAgentTime_s(m, 0, {0, 0}, {0, 1}, -1, 0.0), 34.0);
}
