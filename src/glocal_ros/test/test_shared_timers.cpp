// SharedTimers (shared_timers.h): each member's callback runs on its own queue, one period after
// it started and then once per tick; a stuck queue misses its firings, a stopped member runs none
// that was posted, and destroying a member waits for the firing that is running.
#include <gtest/gtest.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "glocal_ros/shared_timers.h"

namespace {

// A callback queue served by a thread of its own until destroyed (a nodelet's queue).
struct ServedQueue {
  ros::CallbackQueue queue;
  std::atomic<bool> run{true};
  std::thread thread{[this] {
    while (run) queue.callAvailable(ros::WallDuration(0.01));
  }};
  ~ServedQueue() {
    run = false;
    thread.join();
  }
};

// The timers' own ticks run on a queue with a spinner of their own (agents_node's main thread).
struct Hub {
  ros::CallbackQueue queue;
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner{1, &queue};
  glocal_ros::SharedTimers timers{[this] {
    nh.setCallbackQueue(&queue);
    return nh;
  }()};
  Hub() { spinner.start(); }
};

double now() { return ros::WallTime::now().toSec(); }

TEST(SharedTimers, EachMemberRunsOnItsOwnQueueAndAStuckQueueMissesItsFirings) {
  Hub hub;
  ServedQueue served;
  ros::CallbackQueue stuck;  // nobody serves it: a hung agent
  std::atomic<int> on_served{0}, on_stuck{0};
  std::thread::id where;
  auto a = hub.timers.every(0.1, &served.queue, [&] {
    where = std::this_thread::get_id();
    ++on_served;
  });
  auto b = hub.timers.every(0.1, &stuck, [&] { ++on_stuck; });
  ros::WallDuration(1.05).sleep();
  const int served_count = on_served;
  EXPECT_GE(served_count, 5);  // about 9: the first a period after the start
  EXPECT_LE(served_count, 11);
  EXPECT_EQ(where, served.thread.get_id());
  EXPECT_EQ(on_stuck, 0);  // not run by the timers' thread nor the other queue's
  stuck.callAvailable();   // posted where it belongs: one firing waits, as with a roscpp timer
  EXPECT_EQ(on_stuck, 1);
  ros::WallDuration(0.25).sleep();
  stuck.callAvailable();
  EXPECT_EQ(on_stuck, 2);
}

TEST(SharedTimers, AStoppedMemberRunsNoFiringPostedBeforeTheStopAndAStartedOneRunsAgain) {
  Hub hub;
  ros::CallbackQueue queue;
  int count = 0;
  auto t = hub.timers.every(0.05, &queue, [&] { ++count; });
  ros::WallDuration(0.3).sleep();  // a firing posted, not run
  t.stop();
  queue.callAvailable();
  EXPECT_EQ(count, 0);
  t.start();
  ros::WallDuration(0.3).sleep();
  queue.callAvailable();
  EXPECT_EQ(count, 1);
}

TEST(SharedTimers, AFiringPostedBeforeAStopDoesNotRunAfterARestart) {
  Hub hub;
  ros::CallbackQueue queue;
  int count = 0;
  auto t = hub.timers.every(0.05, &queue, [&] { ++count; });
  ros::WallDuration(0.2).sleep();  // a firing posted
  t.stop();
  t.start();  // due a period from now: the old firing is not its firing
  queue.callAvailable();
  EXPECT_EQ(count, 0);
}

TEST(SharedTimers, AMemberStartedOffTheTicksPhaseFiresNoSoonerThanAPeriodAfterItsStart) {
  Hub hub;
  ServedQueue served;
  auto early = hub.timers.every(0.5, &served.queue, [] {});  // the ticks of period 0.5 begin here
  ros::WallDuration(0.3).sleep();
  std::mutex m;
  std::vector<double> calls;
  const double started = now();
  auto late = hub.timers.every(0.5, &served.queue, [&] {
    std::lock_guard<std::mutex> lock(m);
    calls.push_back(now());
  });
  ros::WallDuration(1.3).sleep();  // ticks at about 0.5, 1.0 and 1.5 after `early`: 0.2, 0.7, 1.2 after `late`
  std::lock_guard<std::mutex> lock(m);
  ASSERT_GE(calls.size(), 1u);
  EXPECT_GE(calls[0] - started, 0.49);  // not at the tick 0.2 s after its start
  EXPECT_LT(calls[0] - started, 1.1);
}

TEST(SharedTimers, DestroyingAMemberWaitsForItsRunningFiringAndEndsIt) {
  Hub hub;
  ServedQueue served;
  std::atomic<bool> running{false}, finished{false};
  std::atomic<int> count{0};
  auto t = hub.timers.every(0.05, &served.queue, [&] {
    ++count;
    running = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    finished = true;
  });
  while (!running) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  t = glocal_ros::SharedTimers::Timer();  // the member goes while its firing runs
  EXPECT_TRUE(finished);
  const int after = count;
  ros::WallDuration(0.3).sleep();
  EXPECT_EQ(count, after);
}

TEST(SharedTimers, APeriodThatIsNotPositiveIsRefused) {
  Hub hub;
  ros::CallbackQueue queue;
  EXPECT_THROW(hub.timers.every(0.0, &queue, [] {}), std::invalid_argument);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "glocal_ros_shared_timers_test");
  ros::NodeHandle nh;  // starts the node
  return RUN_ALL_TESTS();
}
