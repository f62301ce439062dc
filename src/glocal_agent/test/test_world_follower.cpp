// WorldFollower (agent_node_world.h): updates taken in order from a keyframe, a repeat or an old
// one ignored, and for an update whose base it missed a world_resync naming the agent and the
// tick it holds (the environment then answers with a keyframe, which it takes).
#include <glocal_msgs/WorldResync.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <boost/make_shared.hpp>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "glocal_agent/agent_node_world.h"
#include "glocal_ros/world_update_messages.h"

using glocal_agent::WorldFollower;
using glocal_agent::WorldView;

namespace {
glocal::Mission mission() {
  glocal::Mission m;
  m.name = "follower";
  m.v_max = 10.0;
  m.capabilities = {"c"};
  m.agents = {{"a0", {0, 0}, 0b1}, {"a1", {10, 0}, 0b1}};
  m.tasks = {{"t0", {1, 1}, 0, 4.0}, {"t1", {2, 2}, 0, 4.0}};
  return m;
}

glocal_msgs::WorldState world(std::uint32_t tick, double a1_x) {
  glocal_msgs::WorldState w;
  w.tick = tick;
  w.agents.resize(2);
  w.agents[0].agent = "a0";
  w.agents[0].allocated_tasks = {"t0"};
  w.agents[1].agent = "a1";
  w.agents[1].x = a1_x;
  w.agents[1].allocated_tasks = {"t1"};
  for (auto& s : w.agents) s.tick = tick;
  return w;
}

// An update as a subscriber gets it.
glocal_msgs::WorldUpdate::ConstPtr sent(glocal_msgs::WorldUpdate u) {
  return boost::make_shared<const glocal_msgs::WorldUpdate>(std::move(u));
}

struct ResyncListener {
  std::mutex mutex;
  std::vector<glocal_msgs::WorldResync> heard;
  void on(const glocal_msgs::WorldResync& msg) {
    std::lock_guard<std::mutex> lock(mutex);
    heard.push_back(msg);
  }
  std::size_t count() {
    std::lock_guard<std::mutex> lock(mutex);
    return heard.size();
  }
};

// Waits (wall time, test only) until `done` or 5 s.
template <class Done>
bool waitFor(Done done) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(5.0);
  while (!done() && ros::WallTime::now() < until) ros::WallDuration(0.01).sleep();
  return done();
}
}  // namespace

TEST(WorldFollower, TakesUpdatesInOrderAndAsksForAKeyframeAfterAGap) {
  ros::NodeHandle nh;
  const glocal::Mission m = mission();
  glocal_ros::SharedTimers timers(nh);
  WorldFollower follower(nh, m, "a1", timers, std::make_shared<glocal_agent::WorldUpdateCache>());
  ResyncListener listener;
  ros::Subscriber sub = nh.subscribe("world_resync", 10, &ResyncListener::on, &listener);
  ASSERT_TRUE(waitFor([&] { return follower.resyncSubscribers() > 0; }));

  const auto w3 = world(3, 1.0), w4 = world(4, 1.5), w5 = world(5, 2.0), w6 = world(6, 2.5);
  EXPECT_EQ(follower.take(sent(glocal_ros::worldUpdate(&w3, w4))), nullptr);  // nothing held: not taken
  ASSERT_TRUE(waitFor([&] { return listener.count() == 1; }));
  const WorldView* taken = follower.take(sent(glocal_ros::worldUpdate(nullptr, w3)));  // the keyframe
  ASSERT_NE(taken, nullptr);
  EXPECT_EQ(taken->tick, 3u);
  taken = follower.take(sent(glocal_ros::worldUpdate(&w3, w4)));
  ASSERT_NE(taken, nullptr);
  EXPECT_EQ(taken->positions[1].x, 1.5);                                      // a1 only moved: a progressed entry
  EXPECT_EQ(follower.take(sent(glocal_ros::worldUpdate(&w3, w4))), nullptr);  // a repeat
  EXPECT_EQ(follower.take(sent(glocal_ros::worldUpdate(&w5, w6))), nullptr);  // update 5 went missing
  ASSERT_TRUE(waitFor([&] { return listener.count() == 2; }));
  {
    std::lock_guard<std::mutex> lock(listener.mutex);
    EXPECT_EQ(listener.heard[0].held_tick, -1);
    EXPECT_EQ(listener.heard[1].requester, "a1");
    EXPECT_EQ(listener.heard[1].held_tick, 4);
  }
  taken = follower.take(sent(glocal_ros::worldUpdate(nullptr, w6)));  // the environment's answer
  ASSERT_NE(taken, nullptr);
  EXPECT_EQ(taken->tick, 6u);
  EXPECT_EQ(taken->positions[1].x, 2.5);
  EXPECT_EQ(listener.count(), 2u);  // nothing asked for when nothing was missed

  // Tick 8 came and runs from world state 7, which does not come (its update was lost, and in
  // lockstep nothing later can come before this agent's state of tick 8): asked for again.
  follower.awaiting(8);
  ASSERT_TRUE(waitFor([&] { return listener.count() == 3; })) << "no keyframe asked for while tick 8 waited";
  {
    std::lock_guard<std::mutex> lock(listener.mutex);
    EXPECT_EQ(listener.heard[2].held_tick, 6);
  }
  const auto w7 = world(7, 3.0);
  ASSERT_NE(follower.take(sent(glocal_ros::worldUpdate(&w6, w7))), nullptr);  // it came: no more asking
  ros::WallDuration(1.5).sleep();
  EXPECT_EQ(listener.count(), 3u);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "glocal_agent_world_follower_test");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);  // the listener's callbacks; the test thread waits on them
  spinner.start();
  return RUN_ALL_TESTS();
}
