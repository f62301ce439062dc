// World states as keyframe plus deltas (world_update_messages.h): the delta of hand-built
// worlds, field by field, and the world a chain of updates rebuilds, equal to the world state
// sent whole at every step of a long random run.
#include <gtest/gtest.h>

#include <random>

#include "glocal_ros/world_update_messages.h"

using namespace glocal_ros;
using glocal_msgs::AgentState;

namespace {
glocal::Mission updatesMission() {
  glocal::Mission m;
  m.name = "updates";
  m.v_max = 10.0;
  m.capabilities = {"c", "d"};
  m.agents = {{"a0", {0, 0}, 0b11}, {"a1", {10, 0}, 0b11}, {"a2", {20, 0}, 0b01}};
  m.tasks = {{"t0", {1, 1}, 0, 4.0}, {"t1", {2, 2}, 0, 4.0}, {"t2", {3, 3}, 1, 4.0}, {"t3", {4, 4}, 0, 4.0}};
  return m;
}

AgentState entry(const std::string& agent, std::uint32_t tick, double x, std::uint8_t mode,
                 std::vector<std::string> allocated) {
  AgentState s;
  s.agent = agent;
  s.tick = tick;
  s.x = x;
  s.y = 1.0;
  s.state = mode;
  s.current_task = allocated.empty() ? "" : allocated.front();
  s.allocated_tasks = std::move(allocated);
  return s;
}

// Tick 4: a0 drives to t0, a1 works on t1, a2 waits for t2 and t3.
glocal_msgs::WorldState tick4() {
  glocal_msgs::WorldState w;
  w.tick = 4;
  w.agents = {entry("a0", 4, 1.0, AgentState::EXECUTE, {"t0"}), entry("a1", 4, 2.0, AgentState::EXECUTE, {"t1"}),
              entry("a2", 4, 3.0, AgentState::IDLE, {"t2", "t3"})};
  w.agents[1].work_done_s = 1.0;
  return w;
}
}  // namespace

TEST(WorldUpdate, ADeltaCarriesProgressChangedEntriesAndNewNamesOnly) {
  const glocal_msgs::WorldState before = tick4();
  glocal_msgs::WorldState after = before;
  after.tick = 5;
  for (auto& s : after.agents) s.tick = 5;
  after.agents[0].x = 1.5;                     // a0 drove on: progress only
  after.agents[1].work_done_s = 2.0;           // a1 worked on: progress only
  after.agents[2].state = AgentState::BROKEN;  // a2 failed: a changed entry
  after.broken_agents = {"a2"};
  after.completed_tasks = {"t3"};
  after.replan_pending = true;
  after.replan_requested_tick = 5;
  const glocal_msgs::WorldUpdate u = worldUpdate(&before, after);
  EXPECT_FALSE(u.keyframe);
  EXPECT_EQ(u.tick, 5u);
  EXPECT_EQ(u.base_tick, 4u);
  EXPECT_EQ(u.progressed, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(u.progressed_x, (std::vector<double>{1.5, 2.0}));
  EXPECT_EQ(u.progressed_work_done_s, (std::vector<double>{0.0, 2.0}));
  ASSERT_EQ(u.changed.size(), 1u);
  EXPECT_EQ(u.changed[0].agent, "a2");
  EXPECT_EQ(u.completed_tasks, (std::vector<std::string>{"t3"}));
  EXPECT_EQ(u.broken_agents, (std::vector<std::string>{"a2"}));
  EXPECT_TRUE(u.replan_pending);
  glocal_msgs::WorldState held = before;
  applyWorldUpdate(updatesMission(), held, u);
  EXPECT_EQ(held, after);
}

TEST(WorldUpdate, AnAgentThatDidNotChangeIsNotInTheDelta) {
  glocal_msgs::WorldState after = tick4();
  after.tick = 5;
  for (auto& s : after.agents) s.tick = 5;
  const glocal_msgs::WorldState before = tick4();
  const glocal_msgs::WorldUpdate u = worldUpdate(&before, after);
  EXPECT_TRUE(u.progressed.empty());
  EXPECT_TRUE(u.changed.empty());
  glocal_msgs::WorldState held = before;
  applyWorldUpdate(updatesMission(), held, u);
  EXPECT_EQ(held, after);  // the ticks of the entries follow the world's
}

TEST(WorldUpdate, AKeyframeHoldsTheWholeWorldAndAppliesToAnything) {
  const glocal_msgs::WorldState w = tick4();
  const glocal_msgs::WorldUpdate k = worldUpdate(nullptr, w);
  EXPECT_TRUE(k.keyframe);
  EXPECT_EQ(k.base_tick, 4u);
  EXPECT_EQ(k.changed.size(), 3u);
  glocal_msgs::WorldState held;  // nothing held
  applyWorldUpdate(updatesMission(), held, k);
  EXPECT_EQ(held, w);
  glocal_msgs::WorldState other = tick4();
  other.completed_tasks = {"t0", "t1"};  // another world entirely
  applyWorldUpdate(updatesMission(), other, k);
  EXPECT_EQ(other, w);
}

TEST(WorldUpdate, ANameLeavingAListThatOnlyGrowsMakesAKeyframe) {
  glocal_msgs::WorldState before = tick4();
  before.completed_tasks = {"t0"};
  glocal_msgs::WorldState after = tick4();
  after.tick = 5;
  for (auto& s : after.agents) s.tick = 5;
  const glocal_msgs::WorldUpdate u = worldUpdate(&before, after);
  EXPECT_TRUE(u.keyframe);
  applyWorldUpdate(updatesMission(), before, u);
  EXPECT_EQ(before, after);
}

TEST(WorldUpdate, WhoTakesWhich) {
  glocal_msgs::WorldUpdate d;
  d.tick = 6;
  d.base_tick = 5;
  EXPECT_TRUE(takesUpdate(5, d));
  EXPECT_FALSE(takesUpdate(6, d));  // a repeat
  EXPECT_FALSE(missedBase(6, d));
  EXPECT_FALSE(takesUpdate(4, d));  // one went missing
  EXPECT_TRUE(missedBase(4, d));
  EXPECT_TRUE(missedBase(-1, d));  // nothing held yet
  d.keyframe = true;
  EXPECT_TRUE(takesUpdate(-1, d));
  EXPECT_TRUE(takesUpdate(2, d));
  EXPECT_FALSE(takesUpdate(6, d));
}

TEST(WorldUpdate, WhatDoesNotFitTheMissionIsRefused) {
  const glocal::Mission m = updatesMission();
  glocal_msgs::WorldState held = tick4();
  glocal_msgs::WorldUpdate u;
  u.tick = 5;
  u.base_tick = 4;
  u.progressed = {3};  // the mission has 3 agents
  u.progressed_x = u.progressed_y = u.progressed_work_done_s = {0.0};
  EXPECT_THROW(applyWorldUpdate(m, held, u), std::invalid_argument);
  u.progressed = {0};
  u.progressed_y.clear();
  EXPECT_THROW(applyWorldUpdate(m, held, u), std::invalid_argument);
  u.progressed_y = {0.0};
  u.completed_tasks = {"bogus"};
  EXPECT_THROW(applyWorldUpdate(m, held, u), std::invalid_argument);
  u.completed_tasks.clear();
  u.changed = {entry("intruder", 5, 0, AgentState::IDLE, {})};
  EXPECT_THROW(applyWorldUpdate(m, held, u), std::invalid_argument);
  glocal_msgs::WorldState empty;  // a delta needs its base
  u.changed.clear();
  EXPECT_THROW(applyWorldUpdate(m, empty, u), std::invalid_argument);
}

// A long random run as the environment publishes it: each tick some agents move or work, some
// change task, state or capabilities, tasks complete and agents fail (only ever added). The chain
// of updates, with a keyframe every 7 ticks, holds each tick's world exactly.
TEST(WorldUpdate, AChainOfUpdatesRebuildsEveryWorldOfARandomRun) {
  const glocal::Mission m = updatesMission();
  std::mt19937 rng(11);
  auto chance = [&](double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; };
  glocal_msgs::WorldState world = tick4();
  glocal_msgs::WorldState held;
  std::optional<glocal_msgs::WorldState> last;
  int deltas = 0;
  for (std::uint32_t t = 5; t < 400; ++t) {
    world.tick = t;
    for (auto& s : world.agents) {
      s.tick = t;
      if (chance(0.6)) s.x += 0.25;
      if (chance(0.3)) s.work_done_s += 1.0;
      if (chance(0.1)) s.state = static_cast<std::uint8_t>(rng() % 4);
      if (chance(0.05)) s.allocated_tasks = {m.tasks[rng() % 4].name};
      if (chance(0.05)) s.completed_now = chance(0.5) ? std::vector<std::string>{} : std::vector<std::string>{"t1"};
      if (chance(0.02)) s.lost_capabilities = {"d"};
    }
    if (chance(0.05)) {  // a completion, in the mission's order
      const std::string task = m.tasks[rng() % 4].name;
      std::vector<std::string> all;
      for (const auto& k : m.tasks) {
        const bool in = std::find(world.completed_tasks.begin(), world.completed_tasks.end(), k.name) !=
                        world.completed_tasks.end();
        if (in || k.name == task) all.push_back(k.name);
      }
      world.completed_tasks = all;
    }
    if (t == 200) world.broken_agents = {"a1"};
    world.replan_pending = chance(0.1);
    const bool keyframe = !last || t % 7 == 0;
    const glocal_msgs::WorldUpdate u = worldUpdate(keyframe ? nullptr : &*last, world);
    EXPECT_EQ(u.keyframe, keyframe);
    deltas += !u.keyframe;
    ASSERT_TRUE(takesUpdate(last ? static_cast<long long>(last->tick) : -1, u));
    applyWorldUpdate(m, held, u);
    ASSERT_EQ(held, world) << "tick " << t;
    last = world;
  }
  EXPECT_GT(deltas, 300);
}
