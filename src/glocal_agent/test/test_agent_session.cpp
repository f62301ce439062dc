// One agent's sequencing (AgentSession) with a recording port. The mission: three agents on a
// line, tick 1 s, v_max 10 m/s, durations 0; a0 at (0, 0) with plan [t0 (10 m away), t1 (90 m)],
// so tick 0 completes t0 and leaves [t1].
#include <gtest/gtest.h>

#include "glocal_agent/agent_session.h"
#include "test_worlds.h"

using namespace glocal_agent;

namespace {
glocal::Mission sessionMission() {
  glocal::Mission m;
  m.name = "session";
  m.v_max = 10.0;
  m.capabilities = {"c", "d"};
  m.agents = {{"a0", {0, 0}, 0b01}, {"a1", {100, 0}, 0b01}, {"a2", {200, 0}, 0b10}};
  m.tasks = {{"t0", {10, 0}, 0, 0.0}, {"t1", {90, 0}, 0, 0.0}, {"t2", {150, 0}, 0, 0.0}, {"t3", {210, 0}, 1, 0.0}};
  return m;
}

glocal::RunConfig run() {
  glocal::RunConfig c;
  c.tick_s = 1.0;
  return c;
}

struct Recorder : AgentSessionPort {
  std::vector<StateReport> states;
  std::vector<std::pair<std::uint32_t, bool>> reports;  // (tick, leaving)
  std::vector<NegotiationJob> jobs;
  void publishState(const StateReport& s) override { states.push_back(s); }
  void report(std::uint32_t tick, bool leaving) override { reports.emplace_back(tick, leaving); }
  void negotiate(NegotiationJob job) override { jobs.push_back(std::move(job)); }
};

WorldView worldAt(const glocal::Mission& m, std::uint32_t tick) {
  WorldView w = glocal_test::startWorld(m);
  w.tick = tick;
  return w;
}

// The notice tests' failure: world state 4 has a1 holding t2 then t1, a1 fails at tick 5, and
// world state 5 shows it broken.
WorldView a1Holding(const glocal::Mission& m) {
  WorldView w = worldAt(m, 4);
  w.allocated[1] = {2, 1};
  return w;
}
Notice a1FailsAt5() {
  Notice n;
  n.tick = 5;
  n.failed_agent = 1;
  return n;
}
WorldView a1Broken(const glocal::Mission& m) {
  WorldView w = worldAt(m, 5);
  w.broken[1] = true;
  return w;
}
}  // namespace

TEST(AgentSession, ATickWaitsForThePlanThenRunsAndReportsItsState) {
  const auto m = sessionMission();
  Recorder port;
  AgentSession s(m, 0, run(), port);
  s.tick(0);
  EXPECT_TRUE(s.waitingForPlan());
  EXPECT_TRUE(port.states.empty());
  s.plan(PlanView{0, 0, 0, {0, 1}});
  EXPECT_FALSE(s.waitingForPlan());
  ASSERT_EQ(port.states.size(), 1u);
  EXPECT_EQ(port.states[0].tick, 0u);
  EXPECT_EQ(port.states[0].completed_now, std::vector<int>{0});
  EXPECT_EQ(port.states[0].allocated, std::vector<int>{1});
}

TEST(AgentSession, ATickAheadOfItsWorldStateRunsWhenThatWorldStateComes) {
  const auto m = sessionMission();
  Recorder port;
  AgentSession s(m, 0, run(), port);
  s.plan(PlanView{0, 0, 0, {0, 1}});
  s.tick(0);
  s.tick(1);  // world state 0 is not in yet
  EXPECT_EQ(port.states.size(), 1u);
  EXPECT_TRUE(s.world(worldAt(m, 0)));
  ASSERT_EQ(port.states.size(), 2u);
  EXPECT_EQ(port.states[1].tick, 1u);
  EXPECT_FALSE(s.world(worldAt(m, 0)));  // sent again: not taken twice
  EXPECT_EQ(s.lastWorldTick(), 0);
}

TEST(AgentSession, ATickSentAgainIsTakenOnce) {
  const auto m = sessionMission();
  Recorder port;
  AgentSession s(m, 0, run(), port);
  s.plan(PlanView{0, 0, 0, {0, 1}});
  s.tick(0);
  s.tick(0);  // a respawned clock sends its current tick again
  ASSERT_EQ(port.states.size(), 1u);
  EXPECT_TRUE(s.world(worldAt(m, 0)));
  s.tick(1);
  s.tick(1);
  s.tick(0);  // nor an older one
  ASSERT_EQ(port.states.size(), 2u);
  EXPECT_EQ(port.states[1].tick, 1u);
  // A tick waiting for its world state counts as taken too.
  s.tick(2);
  s.tick(2);
  EXPECT_TRUE(s.world(worldAt(m, 1)));
  ASSERT_EQ(port.states.size(), 3u);
  EXPECT_EQ(port.states[2].tick, 2u);
}

TEST(AgentSession, ANoticeBecomesANegotiationOnceItsWorldStateIsIn) {
  const auto m = sessionMission();
  Recorder port;
  AgentSession s(m, 0, run(), port);
  s.world(worldAt(m, 3));
  s.world(a1Holding(m));  // the view a1's pending tasks come from
  EXPECT_TRUE(s.notice(a1FailsAt5()));
  EXPECT_TRUE(port.jobs.empty());  // not before world state 5
  s.world(a1Broken(m));
  ASSERT_EQ(port.jobs.size(), 1u);
  EXPECT_EQ(port.jobs[0].tick, 5u);
  EXPECT_EQ(port.jobs[0].failed_agent, 1);
  EXPECT_EQ(port.jobs[0].pending, (std::vector<int>{2, 1}));  // a1's allocation, from this agent's view
  EXPECT_TRUE(port.reports.empty());                          // the negotiation's end reports the tick
}

TEST(AgentSession, ANoticeToldAgainIsTakenOnce) {
  // A respawned environment tells the last closed tick's notice again (docs/faults.md): an agent
  // that had it negotiates once, whether the repeat comes before or after the world state.
  const auto m = sessionMission();
  Recorder port;
  AgentSession s(m, 0, run(), port);
  s.world(a1Holding(m));
  const Notice n = a1FailsAt5();
  EXPECT_TRUE(s.notice(n));
  EXPECT_TRUE(s.notice(n));  // acknowledged, nothing more
  s.world(a1Broken(m));
  EXPECT_TRUE(s.notice(n));
  s.world(worldAt(m, 6));  // no negotiation left behind for the next world state either
  ASSERT_EQ(port.jobs.size(), 1u);
  EXPECT_EQ(port.jobs[0].tick, 5u);
  EXPECT_EQ(port.jobs[0].pending, (std::vector<int>{2, 1}));
}

TEST(AgentSession, ARealFaultsTasksAreTakenAsNamed) {
  const auto m = sessionMission();
  Recorder port;
  AgentSession s(m, 0, run(), port);
  WorldView w = worldAt(m, 0);
  w.allocated[1] = {2};
  s.world(w);
  Notice n;
  n.tick = 1;
  n.failed_agent = 1;
  n.real = true;
  n.tasks = {1, 2};  // the environment's list, not the stale view
  s.notice(n);
  s.world(worldAt(m, 1));
  ASSERT_EQ(port.jobs.size(), 1u);
  EXPECT_EQ(port.jobs[0].pending, (std::vector<int>{1, 2}));
}

TEST(AgentSession, TheVictimNegotiatesNothingAndLeavesWithItsWorldState) {
  const auto m = sessionMission();
  Recorder port;
  AgentSession s(m, 0, run(), port);
  Notice n;
  n.tick = 2;
  n.failed_agent = 0;  // this agent
  s.notice(n);
  EXPECT_FALSE(s.replyTo(1));  // a broken agent does not communicate
  EXPECT_FALSE(s.award(1));
  s.world(worldAt(m, 2));
  EXPECT_TRUE(port.jobs.empty());
  ASSERT_EQ(port.reports.size(), 1u);
  EXPECT_EQ(port.reports[0], std::make_pair(2u, true));
  EXPECT_TRUE(s.left());
  EXPECT_FALSE(s.world(worldAt(m, 3)));
}

TEST(AgentSession, AnAgentDeclaredFailedLeavesWhateverItThinksOfItself) {
  const auto m = sessionMission();
  Recorder port;
  AgentSession s(m, 0, run(), port);
  WorldView w = worldAt(m, 7);
  w.broken[0] = true;
  s.world(w);
  EXPECT_TRUE(s.left());
  ASSERT_EQ(port.reports.size(), 1u);
  EXPECT_EQ(port.reports[0], std::make_pair(7u, true));
}

TEST(AgentSession, AFailureWithNothingPendingStillGoesToTheNegotiator) {
  const auto m = sessionMission();
  Recorder port;
  AgentSession s(m, 0, run(), port);
  Notice n;
  n.tick = 3;
  n.failed_agent = 2;  // a2 held nothing
  s.notice(n);
  s.world(worldAt(m, 3));
  // Its end reports the tick: the clock waits for every agent told.
  ASSERT_EQ(port.jobs.size(), 1u);
  EXPECT_TRUE(port.jobs[0].pending.empty());
  EXPECT_TRUE(port.reports.empty());
}

TEST(AgentSession, AStateGoesAgainUntilItsWorldStateComes) {
  const auto m = sessionMission();
  Recorder port;
  AgentSession s(m, 0, run(), port, /*keep_last_state=*/true);
  EXPECT_FALSE(s.unconfirmedState());
  s.plan(PlanView{0, 0, 0, {0, 1}});
  s.tick(0);
  ASSERT_TRUE(s.unconfirmedState());
  EXPECT_EQ(s.unconfirmedState()->tick, 0u);
  s.world(worldAt(m, 0));
  EXPECT_FALSE(s.unconfirmedState());
  Recorder lossless;
  AgentSession q(m, 0, run(), lossless);
  q.plan(PlanView{0, 0, 0, {0, 1}});
  q.tick(0);
  EXPECT_FALSE(q.unconfirmedState());  // nothing kept without message loss
}
