// Executing the ECTSP extensions (docs/design.md §14): own speeds, the drive to the nearest depot,
// linked tasks inserted in their order, and a local repair that moves a chain as one unit.
#include <gtest/gtest.h>

#include "glocal_agent/agent_core.h"
#include "glocal_agent/route_executor.h"
#include "test_worlds.h"

using namespace glocal_agent;

namespace {
// Two agents on the x axis; a0 does "c" only, a1 "c" and "d". t0 (x = 40) -> t1 (x = 80), linked;
// t2 (x = 60) alone.
// Depots at (0, 50) and (100, 30).
glocal::Mission mission() {
  glocal::Mission m;
  m.name = "chain";
  m.v_max = 10.0;
  m.capabilities = {"c", "d"};
  m.agents = {{"a0", {0, 0}, 0b01}, {"a1", {100, 0}, 0b11}};
  m.tasks = {{"t0", {40, 0}, 0, 0.0}, {"t1", {80, 0}, 1, 0.0}, {"t2", {60, 0}, 0, 0.0}};
  m.tasks[0].before = {1};
  m.depots = {{0, 50}, {100, 30}};
  return m;
}

WorldView world(const glocal::Mission& m) { return glocal_test::startWorld(m); }

std::vector<int> route(const RouteExecutor& ex) { return {ex.route().begin(), ex.route().end()}; }
}  // namespace

TEST(RouteExecutor, DrivesAtItsOwnSpeed) {
  auto m = mission();
  m.depots.clear();
  RouteExecutor ex(m, {0, 0}, 4.0);  // 40 m to t0 at 4 m/s: 10 s
  ex.setRoute({0});
  EXPECT_TRUE(ex.advance(9.5).empty());
  EXPECT_DOUBLE_EQ(ex.position().x, 38.0);
  EXPECT_EQ(ex.advance(0.5), std::vector<int>{0});
}

TEST(RouteExecutor, DrivesToTheNearestDepotAfterItsLastTask) {
  const auto m = mission();
  RouteExecutor ex(m, {100, 0});
  ex.setRoute({2});  // t2 at (60, 0) after 4 s; nearest depot (100, 30): 50 m, 5 s; (0, 50): 78 m
  EXPECT_EQ(ex.advance(4.0, true), std::vector<int>{2});
  EXPECT_FALSE(ex.arrived());
  ex.advance(2.5, true);
  EXPECT_DOUBLE_EQ(ex.position().x, 80.0);  // half-way: 25 m of 50
  EXPECT_DOUBLE_EQ(ex.position().y, 15.0);
  ex.advance(2.5, false);  // told to stay (a re-plan is pending): it does not move
  EXPECT_DOUBLE_EQ(ex.position().x, 80.0);
  ex.advance(3.0, true);
  EXPECT_TRUE(ex.arrived());
  EXPECT_DOUBLE_EQ(ex.position().x, 100.0);
  EXPECT_DOUBLE_EQ(ex.position().y, 30.0);
}

TEST(RouteExecutor, InsertsLinkedTasksInTheirOrder) {
  auto m = mission();
  m.depots.clear();
  m.tasks[1].position = {20, 0};
  RouteExecutor ex(m, {0, 0});
  ex.setRoute({2});
  // Alone, t1 (x = 20) would go first and t0 (x = 40) second; linked, t0 comes first.
  ex.insertInOrder({0, 1});
  const auto r = route(ex);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_LT(std::find(r.begin(), r.end(), 0) - r.begin(), std::find(r.begin(), r.end(), 1) - r.begin());
  EXPECT_EQ(r, (std::vector<int>{0, 1, 2}));  // t0, then t1 right after it (cheapest after t0), then t2
}

TEST(AgentCore, NegotiatesAChainAsOneUnitAndInsertsItWhole) {
  const auto m = mission();
  AgentCore helper(m, 1, 1.0, {});
  auto w = world(m);
  w.allocated[0] = {0, 1, 2};
  helper.observeWorld(w);
  helper.offerPlan(PlanView{0, 0, 0, {}});
  helper.tick(0);
  // a0 failed with t0 -> t1 and t2 pending: two units, heads t0 and t2.
  EXPECT_EQ(helper.onFailure(0), (std::vector<int>{0, 2}));
  EXPECT_EQ(helper.unitOf(0), (std::vector<int>{0, 1}));
  EXPECT_GE(helper.replyTo(0).willingness, 0.0);  // a1 has both capabilities
  helper.award(0);
  helper.tick(1);
  // From x = 100, t1 (x = 80) alone would go before t0 (x = 40); linked, t0 comes first.
  EXPECT_EQ(route(helper.executor()), (std::vector<int>{0, 1}));
}

TEST(AgentCore, DrivesToItsDepotAfterItsLastTaskButNotDuringAReplan) {
  const auto m = mission();
  AgentCore a1(m, 1, 1.0, ReplanTiming{});
  auto w = world(m);
  a1.observeWorld(w);
  a1.offerPlan(PlanView{0, 0, 0, {2}});
  for (std::uint32_t t = 0; t < 4; ++t) a1.tick(t);  // t2 at x = 60: 40 m, done in tick 3
  w.completed[2] = true;
  w.tick = 3;
  w.replan_pending = true;  // a re-plan is pending: it stays where it is
  w.replan_requested_tick = 3;
  a1.observeWorld(w);
  const glocal::Vec2 at = a1.executor().position();
  a1.tick(4);
  EXPECT_EQ(a1.executor().position().x, at.x);
  EXPECT_EQ(a1.executor().position().y, at.y);
  w.replan_pending = false;
  a1.observeWorld(w);
  a1.offerPlan(PlanView{1, 3, 0, {}});  // the re-plan: nothing more for a1
  for (std::uint32_t t = 5; t < 20; ++t) a1.tick(t);  // 50 m to the depot at (100, 30)
  EXPECT_TRUE(a1.executor().arrived());
  EXPECT_DOUBLE_EQ(a1.executor().position().x, 100.0);
  EXPECT_DOUBLE_EQ(a1.executor().position().y, 30.0);
}

TEST(AgentCore, UnwillingWithoutEveryCapabilityOfTheUnit) {
  const auto m = mission();
  AgentCore a0(m, 0, 1.0, {});
  auto w = world(m);
  w.allocated[1] = {0, 1};
  a0.observeWorld(w);
  EXPECT_EQ(a0.onFailure(1), std::vector<int>{0});
  EXPECT_LT(a0.replyTo(0).willingness, 0.0);  // it can do t0, not t1 ("d")
  w.completed[1] = true;
  a0.observeWorld(w);
  EXPECT_GE(a0.replyTo(0).willingness, 0.0);  // t1 done: the unit is t0 alone
}

TEST(AgentCore, APartialFailureDropsTheWholeUnit) {
  const auto m = mission();
  AgentCore a1(m, 1, 1.0, {});
  auto w = world(m);
  a1.observeWorld(w);
  a1.offerPlan(PlanView{0, 0, 0, {2, 0, 1}});
  a1.tick(0);
  // a1 loses "d" (t1 needs it): t1 and its linked t0 go; t2 stays.
  const std::vector<int> needing{1};
  EXPECT_EQ(a1.onFailure(1, &needing, 1), std::vector<int>{0});  // the unit's head
  EXPECT_EQ(route(a1.executor()), std::vector<int>{2});
}

TEST(RouteExecutor, InsertsBeforeALaterLinkedTaskAlreadyInTheRoute) {
  auto m = mission();
  m.depots.clear();
  // From x = 100 with t1 (x = 80) then t2 (x = 60) in the route, the cheapest place for t0
  // (x = 40) alone is the end (20 m more), which would reverse t0 -> t1; it must go before t1.
  RouteExecutor far(m, {100, 0});
  far.setRoute({1, 2});
  far.insertInOrder({0, 1});
  EXPECT_EQ(route(far), (std::vector<int>{0, 1, 2}));
}
