// The agent's world from world updates (agent_messages.h, applyWorldUpdate) equals the world it
// read from the whole world state (worldFromMsg) at every step: keyframe, progress, a changed
// route and lost capability, a completion, a failure. A keyframe decoded once for the agents of
// a process (agent_node_update_cache.h) is that same world, a delta decoded once is applied by each
// agent to its own copy, and changes no other agent's.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/make_shared.hpp>
#include <thread>

#include "glocal_agent/agent_messages.h"
#include "glocal_agent/agent_node_update_cache.h"
#include "glocal_ros/world_update_messages.h"

using namespace glocal_agent;
using glocal_msgs::AgentState;

namespace {
glocal::Mission mission() {
  glocal::Mission m;
  m.name = "agent_updates";
  m.v_max = 10.0;
  m.capabilities = {"c", "d"};
  m.agents = {{"a0", {0, 0}, 0b11}, {"a1", {10, 0}, 0b11}};
  m.tasks = {{"t0", {1, 1}, 0, 4.0}, {"t1", {2, 2}, 1, 4.0}, {"t2", {3, 3}, 0, 4.0}};
  return m;
}

AgentState entry(const std::string& agent, double x, std::vector<std::string> allocated) {
  AgentState s;
  s.agent = agent;
  s.x = x;
  s.y = 2.0;
  s.state = AgentState::EXECUTE;
  s.allocated_tasks = std::move(allocated);
  return s;
}

void expectSame(const WorldView& a, const WorldView& b, const std::string& when) {
  EXPECT_EQ(a.tick, b.tick) << when;
  EXPECT_EQ(a.completed, b.completed) << when;
  EXPECT_EQ(a.allocated, b.allocated) << when;
  EXPECT_EQ(a.broken, b.broken) << when;
  ASSERT_EQ(a.positions.size(), b.positions.size()) << when;
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    EXPECT_EQ(a.positions[i].x, b.positions[i].x) << when;
    EXPECT_EQ(a.positions[i].y, b.positions[i].y) << when;
  }
  EXPECT_EQ(a.lost, b.lost) << when;
  EXPECT_EQ(a.replan_pending, b.replan_pending) << when;
  EXPECT_EQ(a.replan_requested_tick, b.replan_requested_tick) << when;
}

// Tick `tick` of a small run: a0 on {t0, t2} then, from tick 1, on t2 alone with t0 done; a1
// holds t1 at even ticks and nothing at odd ones (a changed entry in every delta).
glocal_msgs::WorldState stateAt(std::uint32_t tick) {
  glocal_msgs::WorldState w;
  w.tick = tick;
  w.agents = {
      entry("a0", 0.5 * tick, tick == 0 ? std::vector<std::string>{"t0", "t2"} : std::vector<std::string>{"t2"}),
      entry("a1", 10.0, tick % 2 == 0 ? std::vector<std::string>{"t1"} : std::vector<std::string>{})};
  if (tick > 0) w.completed_tasks = {"t0"};
  return w;
}

// An update as the subscribers of one process get it: one message behind one pointer.
glocal_msgs::WorldUpdate::ConstPtr sent(const glocal_msgs::WorldState* before, const glocal_msgs::WorldState& after) {
  return boost::make_shared<const glocal_msgs::WorldUpdate>(glocal_ros::worldUpdate(before, after));
}
}  // namespace

TEST(AgentWorldUpdates, TheWorldFromUpdatesIsTheWorldFromTheWholeState) {
  const glocal::Mission m = mission();
  std::vector<glocal_msgs::WorldState> worlds(4);
  worlds[0].tick = 0;
  worlds[0].agents = {entry("a0", 0.0, {"t0", "t2"}), entry("a1", 10.0, {"t1"})};
  worlds[1] = worlds[0];  // a0 drives; a1 loses capability d and t1 goes to a0
  worlds[1].tick = 1;
  worlds[1].agents[0].x = 0.5;
  worlds[1].agents[0].allocated_tasks = {"t0", "t1", "t2"};
  worlds[1].agents[1].allocated_tasks = {};
  worlds[1].agents[1].lost_capabilities = {"d"};
  worlds[1].replan_pending = true;
  worlds[1].replan_requested_tick = 1;
  worlds[2] = worlds[1];  // a0 completes t0
  worlds[2].tick = 2;
  worlds[2].agents[0].x = 1.0;
  worlds[2].agents[0].allocated_tasks = {"t1", "t2"};
  worlds[2].completed_tasks = {"t0"};
  worlds[2].replan_pending = false;
  worlds[3] = worlds[2];  // a1 fails; a0 only drives on (a progressed entry, no name)
  worlds[3].tick = 3;
  worlds[3].agents[0].x = 1.25;
  worlds[3].agents[0].y = 2.5;
  worlds[3].agents[1].state = AgentState::BROKEN;
  worlds[3].broken_agents = {"a1"};
  ASSERT_EQ(glocal_ros::worldUpdate(&worlds[2], worlds[3]).progressed, std::vector<std::uint32_t>{0});
  WorldView view;
  for (std::size_t t = 0; t < worlds.size(); ++t) {
    const auto u = glocal_ros::worldUpdate(t == 0 ? nullptr : &worlds[t - 1], worlds[t]);
    EXPECT_EQ(u.keyframe, t == 0);
    applyWorldUpdate(m, view, u);
    expectSame(view, worldFromMsg(m, worlds[t]), "tick " + std::to_string(t));
  }
  EXPECT_EQ(view.lost[1], glocal::CapabilityMask{0b10});
  EXPECT_TRUE(view.broken[1]);
  EXPECT_TRUE(view.completed[0]);
  EXPECT_EQ(view.positions[0].x, 1.25);
  EXPECT_EQ(view.positions[0].y, 2.5);
  // A keyframe starts over: the capability a1 lost at tick 1 is not kept from before it.
  glocal_msgs::WorldState again = worlds[0];
  again.tick = 4;
  applyWorldUpdate(m, view, glocal_ros::worldUpdate(nullptr, again));
  expectSame(view, worldFromMsg(m, again), "keyframe at tick 4");
}

TEST(AgentWorldUpdates, ADeltaOnAWorldOfAnotherMissionIsRefused) {
  WorldView nothing;  // no keyframe yet
  glocal_msgs::WorldUpdate u;
  u.tick = 1;
  EXPECT_THROW(applyWorldUpdate(mission(), nothing, u), std::invalid_argument);
}

TEST(AgentReadiness, AnAgentWaitsForThePeersAssignTaskButItsOwnAndTheGoneOnesUnlessTheyShareItsProcess) {
  glocal::Mission m = mission();
  m.agents.push_back({"a2", {20, 0}, 0b01});
  m.agents.push_back({"a3", {30, 0}, 0b01});
  const std::vector<std::string> base = {"lock_task", "lock_planner", "request_replan"};
  std::vector<std::string> expected = base;
  expected.insert(expected.end(), {"a0/assign_task", "a3/assign_task"});  // not a1 (itself), not a2 (gone)
  EXPECT_EQ(readinessServices(m, "a1", {"a2"}, false), expected);
  EXPECT_EQ(readinessServices(m, "a1", {"a2"}, true), base);
}

TEST(WorldKeyframes, AKeyframeIsDecodedOnceAndIsTheWorldOfItsWholeState) {
  const glocal::Mission m = mission();
  WorldUpdateCache cache;
  const auto keyframe = sent(nullptr, stateAt(0));
  const auto first = cache.keyframe(m, keyframe);
  expectSame(*first, worldFromMsg(m, stateAt(0)), "decoded");
  EXPECT_EQ(cache.keyframe(m, keyframe), first);  // the same message: the same world, not decoded again
  // An equal message behind another pointer is decoded anew, to an equal world.
  const auto copy = boost::make_shared<const glocal_msgs::WorldUpdate>(*keyframe);
  const auto again = cache.keyframe(m, copy);
  EXPECT_NE(again, first);
  expectSame(*again, *first, "an equal message");
  const glocal_msgs::WorldState w0 = stateAt(0);
  EXPECT_THROW(cache.keyframe(m, sent(&w0, stateAt(1))), std::invalid_argument);  // a delta
}

TEST(WorldKeyframes, AnOlderKeyframeDecodedLateDoesNotEvictTheNewerOne) {
  const glocal::Mission m = mission();
  WorldUpdateCache cache;
  const auto newer = sent(nullptr, stateAt(2)), older = sent(nullptr, stateAt(1));
  const auto kept = cache.keyframe(m, newer);
  expectSame(*cache.keyframe(m, older), worldFromMsg(m, stateAt(1)), "the older one, decoded");
  EXPECT_EQ(cache.keyframe(m, newer), kept);  // still held: not decoded again
}

TEST(WorldKeyframes, TheSameMessageOnAnotherMissionIsDecodedOnThatMission) {
  const glocal::Mission m = mission();
  glocal::Mission reordered = m;  // the same tasks, listed the other way round
  std::reverse(reordered.tasks.begin(), reordered.tasks.end());
  WorldUpdateCache cache;
  const auto keyframe = sent(nullptr, stateAt(1));
  cache.keyframe(m, keyframe);
  const auto world = cache.keyframe(reordered, keyframe);
  expectSame(*world, worldFromMsg(reordered, stateAt(1)), "other mission");
  EXPECT_EQ(world->completed, (std::vector<bool>{false, false, true}));  // t0 is the last there
}

TEST(WorldKeyframes, AKeyframeThatCannotBeDecodedIsNotKept) {
  const glocal::Mission m = mission();
  WorldUpdateCache cache;
  glocal_msgs::WorldState bad = stateAt(1);
  bad.completed_tasks = {"t9"};
  const auto keyframe = sent(nullptr, bad);
  EXPECT_ANY_THROW(cache.keyframe(m, keyframe));
  EXPECT_ANY_THROW(cache.keyframe(m, keyframe));  // decoded (and refused) again, not taken as a world
}

TEST(WorldKeyframes, ADeltaChangesOnlyTheWorldOfTheAgentThatTakesIt) {
  const glocal::Mission m = mission();
  auto cache = std::make_shared<WorldUpdateCache>();
  HeldWorld taker(cache), other(cache);
  const glocal_msgs::WorldState w0 = stateAt(0), w1 = stateAt(1), w2 = stateAt(2);
  const auto keyframe = sent(nullptr, w0);
  const WorldView& shared = other.apply(m, keyframe);
  EXPECT_EQ(&taker.apply(m, keyframe), &shared);  // one world for both
  expectSame(taker.apply(m, sent(&w0, w1)), worldFromMsg(m, w1), "taker after a delta");
  expectSame(other.apply(m, keyframe), worldFromMsg(m, w0), "the other agent's world");
  expectSame(*cache->keyframe(m, keyframe), worldFromMsg(m, w0), "the cached world");
  expectSame(taker.apply(m, sent(&w1, w2)), worldFromMsg(m, w2), "taker after two deltas");
  // A new keyframe replaces the taker's own copy.
  const auto next = sent(nullptr, w2);
  EXPECT_EQ(&taker.apply(m, next), &other.apply(m, next));
}

TEST(WorldDeltas, ADeltaIsDecodedOnceAndEachAgentAppliesItToItsOwnWorld) {
  const glocal::Mission m = mission();
  auto cache = std::make_shared<WorldUpdateCache>();
  HeldWorld first(cache), second(cache);
  const glocal_msgs::WorldState w0 = stateAt(0), w1 = stateAt(1);
  const auto keyframe = sent(nullptr, w0), delta = sent(&w0, w1);
  first.apply(m, keyframe);
  second.apply(m, keyframe);
  const WorldView& a = first.apply(m, delta);
  const WorldView& b = second.apply(m, delta);
  EXPECT_NE(&a, &b);  // each its own world
  expectSame(a, worldFromMsg(m, w1), "first agent");
  expectSame(b, worldFromMsg(m, w1), "second agent");
  const auto decoded = cache->delta(m, delta);
  EXPECT_EQ(cache->delta(m, delta), decoded);  // the same message: decoded once
  EXPECT_EQ(decoded->completed, std::vector<int>{0});
  ASSERT_EQ(decoded->changed.size(), 2u);  // a0's route lost t0, a1's lost t1
  EXPECT_EQ(decoded->changed[1].agent, 1);
  EXPECT_TRUE(decoded->changed[1].allocated.empty());
  EXPECT_THROW(cache->delta(m, keyframe), std::invalid_argument);  // not a delta
  glocal::Mission reordered = m;  // the same delta on another mission: decoded on that one
  std::reverse(reordered.tasks.begin(), reordered.tasks.end());
  EXPECT_EQ(cache->delta(reordered, delta)->completed, std::vector<int>{2});
}

TEST(WorldDeltas, AChangedEntryReplacesTheAgentsWholeEntry) {
  const glocal::Mission m = mission();
  glocal_msgs::WorldState w0 = stateAt(0);
  w0.agents[1].lost_capabilities = {"d"};
  const glocal_msgs::WorldState w1 = stateAt(1);  // a1's entry changed, with no capability lost
  HeldWorld held(std::make_shared<WorldUpdateCache>());
  EXPECT_EQ(held.apply(m, sent(nullptr, w0)).lost[1], glocal::CapabilityMask{0b10});
  expectSame(held.apply(m, sent(&w0, w1)), worldFromMsg(m, w1), "after the delta");
}

TEST(WorldUpdates, ThreadsTakingTheSameUpdatesAllGetTheirWorlds) {
  const glocal::Mission m = mission();
  auto cache = std::make_shared<WorldUpdateCache>();
  constexpr int kTicks = 200;
  std::vector<glocal_msgs::WorldState> states;
  states.reserve(kTicks);
  std::vector<glocal_msgs::WorldUpdate::ConstPtr> updates;  // a keyframe every 10 ticks, deltas between
  for (int t = 0; t < kTicks; ++t) {
    states.push_back(stateAt(t));
    updates.push_back(sent(t % 10 == 0 ? nullptr : &states[t - 1], states.back()));
  }
  std::vector<int> wrong(4, 0);
  std::vector<std::thread> agents;
  for (int i = 0; i < 4; ++i) {
    agents.emplace_back([&, i] {
      HeldWorld held(cache);
      for (int t = 0; t < kTicks; ++t) {
        const WorldView& w = held.apply(m, updates[t]);
        if (w.tick != static_cast<std::uint32_t>(t) || w.positions[0].x != 0.5 * t || w.completed[0] != (t > 0) ||
            w.allocated[1].size() != (t % 2 == 0 ? 1u : 0u)) {
          ++wrong[i];
        }
      }
    });
  }
  for (auto& a : agents) a.join();
  EXPECT_EQ(wrong, std::vector<int>(4, 0));
}
