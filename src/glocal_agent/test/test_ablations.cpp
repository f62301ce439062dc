// The ablations of two negotiation rules (docs/research.md, "Ablations"): a won task appended to
// the route instead of inserted where it costs least, and replies that see the tasks won earlier
// in the round instead of the failure tick's snapshot. Oracles worked out by hand in the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "glocal_agent/agent_core.h"
#include "glocal_agent/repair_forecast.h"
#include "glocal_agent/route_executor.h"
#include "test_worlds.h"

using namespace glocal_agent;

namespace {
glocal::Mission line() { return glocal_test::lineMission("ablations"); }  // test_worlds.h

std::vector<int> routeOf(const AgentCore& core) {
  return {core.executor().route().begin(), core.executor().route().end()};
}

// a1 on its way to t2 wins t1 (a0 failed) and takes it on at the next tick, by `rules`.
AgentCore a1WinsT1(const glocal::Mission& m, NegotiationRules rules) {
  AgentCore core(m, 1, 1.0, {}, 0.0, rules);
  core.offerPlan(PlanView{0, 0, 0, {2}});
  core.tick(0);  // 100 -> 110, towards t2
  core.observeWorld(glocal_test::startWorld(m));
  core.onFailure(0);
  core.award(1);
  core.tick(1);
  return core;
}
}  // namespace

TEST(WonTaskInsertion, CheapestGoesWhereTheRouteGrowsLeast) {
  // From 110 with [t2 (150)]: t1 (90) before t2 adds 20 + 60 - 40 = 40 m, after it 60 m: before.
  // Tick 1 then drives 10 m to 100, towards t1.
  const auto m = line();
  const AgentCore core = a1WinsT1(m, {});
  EXPECT_EQ(routeOf(core), (std::vector<int>{1, 2}));
  EXPECT_DOUBLE_EQ(core.executor().position().x, 100.0);
}

TEST(WonTaskInsertion, AppendPutsTheWonTaskLast) {
  // Appended: [t2, t1]; tick 1 drives on towards t2, to 120.
  const auto m = line();
  const AgentCore core = a1WinsT1(m, {glocal::WonTaskInsertion::Append, glocal::ReplyState::Snapshot});
  EXPECT_EQ(routeOf(core), (std::vector<int>{2, 1}));
  EXPECT_DOUBLE_EQ(core.executor().position().x, 120.0);
}

TEST(WonTaskInsertion, AppendKeepsTheOrderOfLinkedTasksOneOfWhichIsInTheRoute) {
  // From 100 with [t1 (90), t2 (150)], the unit (t0, t2): t2 is there, so t0 must go before it
  // (insertInOrder): before t1 adds 90 + 80 - 10 = 160 m, between t1 and t2 10 + 80 + 140 - 70 =
  // 160 m: the first of equals, [t0, t1, t2]. A plain append would have put t0 after t2.
  const auto m = line();
  RouteExecutor route(m, {100, 0});
  route.setRoute({1, 2});
  route.append({0, 2});
  EXPECT_EQ(std::vector<int>(route.route().begin(), route.route().end()), (std::vector<int>{0, 1, 2}));
  route.append({3});
  EXPECT_EQ(route.route().back(), 3);
}

TEST(ReplyState, SnapshotRepliesIgnoreWhatTheRoundHasAwardedLive) {
  // a1 at 100 with no tasks; t0 (10) is 90 m away. Once a1 has won t1 (90) in the round, a live
  // reply measures from t1 too: 80 m; the snapshot still says 90 m.
  const auto m = line();
  for (const auto state : {glocal::ReplyState::Snapshot, glocal::ReplyState::Live}) {
    AgentCore core(m, 1, 1.0, {}, 0.0, {glocal::WonTaskInsertion::Cheapest, state});
    core.offerPlan(PlanView{0, 0, 0, {}});
    core.tick(0);
    core.observeWorld(glocal_test::startWorld(m));
    core.onFailure(0);
    EXPECT_DOUBLE_EQ(core.replyTo(0).utility, 1.0 / 90.0);
    core.award(1);
    const double expected = state == glocal::ReplyState::Live ? 1.0 / 80.0 : 1.0 / 90.0;
    EXPECT_DOUBLE_EQ(core.replyTo(0).utility, expected) << glocal::name(state);
    core.tick(1);  // the round is over: a1 drove to t1 (done) and measures from there: 80 m
    EXPECT_DOUBLE_EQ(core.replyTo(0).utility, 1.0 / 80.0) << glocal::name(state);
  }
}

TEST(WonTaskInsertion, TheForecastAppendsAsTheAgentsDo) {
  // test_research's round (a2 at 500 fails with t1 (600), t2 (900); a1 at 1000 wins both): cheapest
  // gives a1 [t2, t1] = 400 m = 40 s; appended [t1, t2] = 400 + 300 m = 70 s.
  glocal::Mission m;
  m.name = "forecast";
  m.v_max = 10.0;
  m.capabilities = {"c", "d"};
  m.agents = {{"a0", {0, 0}, 0b01}, {"a1", {1000, 0}, 0b01}, {"a2", {500, 0}, 0b11}};
  m.tasks = {{"t0", {100, 0}, 0, 0.0}, {"t1", {600, 0}, 0, 0.0}, {"t2", {900, 0}, 0, 0.0}};
  WorldView w = glocal_test::startWorld(m);
  w.allocated = {{0}, {}, {1, 2}};
  EXPECT_DOUBLE_EQ(forecastRepair(m, w, {1, 2}, 2, -1, {0, 0, 0}).local_s, 40.0);
  EXPECT_DOUBLE_EQ(forecastRepair(m, w, {1, 2}, 2, -1, {0, 0, 0}, glocal::WonTaskInsertion::Append).local_s, 70.0);
}
