#include <gtest/gtest.h>

#include "glocal_environment/mission_result.h"
#include "glocal_environment/world_book.h"

using namespace glocal_environment;

namespace {
glocal::Mission bookMission() {
  glocal::Mission m;
  m.name = "book";
  m.v_max = 10;
  m.capabilities = {"c", "d"};
  m.agents = {{"a0", {0, 0}, 0b01}, {"a1", {0, 0}, 0b11}, {"a2", {0, 0}, 0b10}};
  m.tasks = {{"t0", {10, 0}, 0, 5}, {"t1", {0, 20}, 1, 0}, {"t2", {30, 0}, 0, 0}};
  return m;
}

AgentReport bookReport(int agent, std::uint32_t tick, std::vector<int> allocated, std::vector<int> done = {}) {
  AgentReport r;
  r.agent = agent;
  r.tick = tick;
  r.allocated = std::move(allocated);
  r.completed_now = std::move(done);
  if (!r.allocated.empty()) r.current_task = r.allocated.front();
  return r;
}
}  // namespace

TEST(WorldBook, FirstCompletionAndRepeatedExecutions) {
  const auto m = bookMission();
  WorldBook w(m);
  w.apply(bookReport(0, 3, {}, {0}));
  w.apply(bookReport(1, 5, {}, {0, 1}));  // t0 repeated
  EXPECT_EQ(w.executions(), 3u);
  EXPECT_EQ(w.completedCount(), 2u);
  EXPECT_EQ(w.completions()[0]->agent, 0);
  EXPECT_EQ(w.completions()[0]->tick, 3u);
  EXPECT_FALSE(w.allComplete());
  w.apply(bookReport(0, 9, {}, {2}));
  EXPECT_TRUE(w.allComplete());
  EXPECT_EQ(w.makespanTicks(), 10u);
}

// Nothing done yet (a mission aborted before its first completion): the makespan is 0 ticks, and
// the first completion at tick 0 makes it 1 (ticks count from 0).
TEST(WorldBook, MakespanBeforeAndAtTheFirstCompletion) {
  const auto m = bookMission();
  WorldBook w(m);
  EXPECT_EQ(w.makespanTicks(), 0u);
  w.apply(bookReport(1, 0, {}, {1}));
  EXPECT_EQ(w.makespanTicks(), 1u);
}

TEST(WorldBook, FlagsCompletionsWithoutCapability) {
  const auto m = bookMission();
  WorldBook w(m);
  EXPECT_EQ(w.apply(bookReport(0, 1, {}, {1})), std::vector<int>{1});  // a0 has no "d"
}

TEST(WorldBook, FailureCandidatesKeepTheMissionFeasible) {
  const auto m = bookMission();
  WorldBook w(m);
  w.apply(bookReport(0, 0, {0}));
  w.apply(bookReport(1, 0, {1}));
  w.apply(bookReport(2, 0, {}));  // idle: not executing
  // a1 is the only executing "d" holder besides a2; losing a1 leaves a2 for t1 -> allowed.
  EXPECT_EQ(w.failureCandidates(), (std::vector<int>{0, 1}));
  w.markBroken(2);
  // Now a1 is the last "d" agent and t1 is unfinished: a1 may not fail.
  EXPECT_EQ(w.failureCandidates(), std::vector<int>{0});
  EXPECT_EQ(w.liveAgents(), (std::vector<int>{0, 1}));
}

TEST(WorldBook, RemainingMakespanFromCurrentPositions) {
  const auto m = bookMission();
  WorldBook w(m);
  AgentReport r = bookReport(0, 0, {0, 2});
  r.work_done_s = 2.0;  // 2 s of t0's 5 s done
  w.apply(r);
  w.apply(bookReport(1, 0, {1}));
  // a0: 1 s to t0 + 3 s work + 2 s to t2 = 6 s; a1: 2 s.
  EXPECT_DOUBLE_EQ(w.remainingMakespan_s(), 6.0);
}

// The timeline's ticks (scripts/plot_run.py), worked by hand: a0 heads for t0 from tick 2 (its
// state first shows t0 as current), does work on it from tick 4, completes it in tick 6 and
// heads for t2 in the same tick, which it completes in tick 7 without a tick of travel or work
// before. a1 takes t1 at tick 1, is pulled off it at tick 2 (current: none) and back at tick 3:
// only the unbroken stretch from 3 counts.
TEST(WorldBook, EachCompletionKnowsWhenItsTravelAndItsWorkStarted) {
  const auto m = bookMission();
  WorldBook w(m);
  auto at = [&](int agent, std::uint32_t tick, int current, double work, std::vector<int> done = {}) {
    AgentReport r =
        bookReport(agent, tick, current >= 0 ? std::vector<int>{current} : std::vector<int>{}, std::move(done));
    r.work_done_s = work;
    w.apply(r);
  };
  at(0, 1, -1, 0);
  at(0, 2, 0, 0);
  at(0, 3, 0, 0);
  at(0, 4, 0, 1.5);
  at(0, 5, 0, 3.5);
  at(0, 6, 2, 0, {0});
  at(0, 7, -1, 0, {2});
  at(1, 1, 1, 0);
  at(1, 2, -1, 0);
  at(1, 3, 1, 0);
  at(1, 5, 1, 0.5);
  at(1, 6, -1, 0, {1});
  const auto& c = w.completions();
  EXPECT_EQ(c[0]->travel_start_tick, 2u);
  EXPECT_EQ(c[0]->work_start_tick, 4u);
  EXPECT_EQ(c[0]->tick, 6u);
  EXPECT_EQ(c[2]->travel_start_tick, 6u);  // became current in tick 6, done in tick 7, no work seen before
  EXPECT_EQ(c[2]->work_start_tick, 7u);
  EXPECT_EQ(c[2]->tick, 7u);
  EXPECT_EQ(c[1]->travel_start_tick, 3u);
  EXPECT_EQ(c[1]->work_start_tick, 5u);
}

TEST(MissionResult, YamlHasTheDesignFields) {
  const auto m = bookMission();
  WorldBook w(m);
  w.apply(bookReport(0, 3, {}, {0, 2}));
  w.apply(bookReport(1, 4, {}, {1}));
  MissionResult r;
  r.approach = "glocal";
  r.seed = 7;
  r.makespan_ticks = w.makespanTicks();
  r.failures = {{2, 1, "agents", FailureCause::Injected, 1}, {1, 4, "", FailureCause::Hang, 2},
                {0, 3, "planner", FailureCause::Injected, 3, FailureExtent::Partial, 1}};
  r.failures[0].tasks = {1, 0};
  r.replans_agents = 1;
  r.replan_intervals = {{3, 8}};
  const std::string yaml = resultToYaml(m, w, r);
  EXPECT_EQ(yaml.find("aborted"), std::string::npos) << "a mission that ran to its end has no aborted key";
  for (const char* needle : {"mission: book", "approach: glocal", "seed: 7", "makespan_ticks: 5",
                             "{agent: a2, tick: 1, repaired_by: agents, cause: injected, kind: full, tasks: [t1, t0]}",
                             "{agent: a1, tick: 4, repaired_by: none, cause: hang, detected_tick: 2, kind: full, tasks: []}",
                             "{agent: a0, tick: 3, repaired_by: planner, cause: injected, kind: partial, capability: d, "
                             "tasks: []}",
                             "replans: {planner: 0, agents: 1}", "replan_intervals:\n  - {requested_tick: 3, effective_tick: 8}",
                             "tasks: {total: 3, completed: 3, executions: 3}",
                             "t1: {agent: a1, tick: 4, travel_start_tick: 4, work_start_tick: 4}"}) {
    EXPECT_NE(yaml.find(needle), std::string::npos) << needle << "\n" << yaml;
  }
  for (const char* wall_key : {"\ntime:", "time_scale", "makespan_s", ", time_s:", "repaired_tick"}) {
    EXPECT_EQ(yaml.find(wall_key), std::string::npos) << "lockstep adds no wall-time key: " << wall_key;
  }
  // Wall time: the makespan (5 ticks of 2 s) and each failure in seconds, a local repair's t_rp.
  r.wall = true;
  r.time_scale = 4.0;
  r.tick_s = 2.0;
  r.failures[0].repaired_tick = 6;
  const std::string wall = resultToYaml(m, w, r);
  for (const char* needle : {"tick_s: 2.0\ntime: wall\ntime_scale: 4.0\nmakespan_s: 10.0\n",
                             "{agent: a2, tick: 1, repaired_by: agents, cause: injected, kind: full, time_s: 2.0, "
                             "repaired_tick: 6, tasks: [t1, t0]}",
                             "{agent: a1, tick: 4, repaired_by: none, cause: hang, detected_tick: 2, kind: full, "
                             "time_s: 8.0, tasks: []}"}) {
    EXPECT_NE(wall.find(needle), std::string::npos) << needle << "\n" << wall;
  }
  r.wall = false;
  r.aborted = "no live agent has capability 'c' for t1";
  EXPECT_NE(resultToYaml(m, w, r).find("\naborted: no live agent has capability 'c' for t1\n"), std::string::npos)
      << resultToYaml(m, w, r);
}

namespace {
// bookMission() with t0 -> t1 (linked: one agent needs "c" and "d", only a1 has both) and a depot at (0, 0).
glocal::Mission linkedMission() {
  glocal::Mission m = bookMission();
  m.tasks[0].before = {1};
  m.depots = {{50, 50}};
  return m;
}
}  // namespace

TEST(WorldBook, WithDepotsTheMissionEndsWhenEveryLiveAgentIsThere) {
  const auto m = linkedMission();
  WorldBook w(m);
  w.apply(bookReport(0, 4, {}, {0, 2}));
  w.apply(bookReport(1, 6, {}, {1}));
  EXPECT_TRUE(w.allComplete());
  EXPECT_FALSE(w.missionDone());  // nobody at the depot
  AgentReport there = bookReport(0, 9, {});
  there.position = {50, 50};
  w.apply(there);
  there.agent = 1;
  there.tick = 12;
  w.apply(there);
  there.agent = 2;
  there.tick = 13;  // a2 stood there before (its report of tick 2 would have been the arrival)
  w.apply(there);
  EXPECT_TRUE(w.missionDone());
  EXPECT_EQ(w.makespanTicks(), 14u);  // the last arrival, tick 13, + 1; the last completion was tick 6
  EXPECT_EQ(*w.arrivals()[0], 9u);
  // A broken agent is not waited for.
  WorldBook v(m);
  v.apply(bookReport(1, 6, {}, {0, 1, 2}));
  v.markBroken(0);
  v.markBroken(2);
  EXPECT_FALSE(v.missionDone());
  there.agent = 1;
  there.tick = 8;
  v.apply(there);
  EXPECT_TRUE(v.missionDone());
  EXPECT_EQ(v.makespanTicks(), 9u);
}

TEST(WorldBook, LinkedTasksNeedOneAgentForTheWholeUnit) {
  const auto m = linkedMission();
  WorldBook w(m);
  w.apply(bookReport(0, 1, {2}));
  w.apply(bookReport(1, 1, {0, 1}));
  w.apply(bookReport(2, 1, {}));
  // Losing a1 would leave t0 -> t1 with a0 ("c") and a2 ("d") but nobody with both.
  EXPECT_EQ(w.failureCandidates(), std::vector<int>{0});
  // a1 losing "d" cannot be repaired either (nobody else has c and d); losing "c" neither.
  EXPECT_TRUE(w.partialFailureCandidates().empty());
  // t0 needs "c" only, but is linked to t1, which needs "d": both are what losing "d" leaves.
  EXPECT_EQ(w.pendingNeeding(1, 1), (std::vector<int>{0, 1}));
  w.apply(bookReport(1, 2, {1}, {0}));  // t0 done: the unit is t1 alone
  EXPECT_EQ(w.pendingNeeding(1, 0), std::vector<int>{});
  EXPECT_EQ(w.failureCandidates(), (std::vector<int>{0, 1}));
}
