#pragma once
// ROS wrapper of the environment: translates agent states, plans and lock calls into Referee
// calls (the rules, ROS-free), publishes the world state each tick, tells the agents of a
// failure one by one, and ends the mission with the result. The failure notices (blocking service
// calls) and the world-state broadcast that follows them run on a notifier thread, and the stall
// watchdog on a callback queue and thread of its own: an agent that hangs while being told of a
// failure blocks neither the node's callbacks (lock services, states) nor the watchdog.
#include <glocal_msgs/AgentState.h>
#include <glocal_msgs/LockPlanner.h>
#include <glocal_msgs/LockTask.h>
#include <glocal_msgs/Plan.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include <map>
#include <memory>
#include <optional>

#include "glocal_core/mission.h"
#include "glocal_core/run_config.h"
#include "glocal_environment/referee.h"

namespace glocal_environment {


class EnvironmentNode {
 public:
  EnvironmentNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private);
  ~EnvironmentNode();
  int exitCode() const { return exit_code_; }

 private:
  void loadParams(ros::NodeHandle& nh);
  void onAgentState(const glocal_msgs::AgentState& state);
  void onPlan(const glocal_msgs::Plan& plan);
  bool onLockTask(glocal_msgs::LockTask::Request& req, glocal_msgs::LockTask::Response& res);
  bool onLockPlanner(glocal_msgs::LockPlanner::Request& req, glocal_msgs::LockPlanner::Response& res);
  void checkReady(const ros::WallTimerEvent&);
  void watchdog(const ros::WallTimerEvent&);
  void tryProcess();
  void notifierLoop();
  void announce(const TickOutcome& out);
  void notifyFailure(int victim, std::uint32_t tick);
  void publishWorld(std::uint32_t tick);
  void finish();

  ros::NodeHandle nh_;
  glocal::RunConfig params_;  // run-wide and environment/ parameters, validated
  std::uint64_t seed_ = 1;
  glocal::Mission mission_;
  std::unique_ptr<Referee> referee_;

  ros::Publisher world_pub_, report_pub_, failure_pub_, result_pub_;
  ros::Subscriber state_sub_, plan_sub_;
  ros::ServiceServer lock_task_srv_, lock_planner_srv_;
  std::vector<ros::ServiceClient> notify_;  // by mission agent index
  ros::WallTimer ready_timer_, watchdog_timer_, shutdown_timer_;
  ros::WallTime started_;
  ros::CallbackQueue watchdog_queue_;
  std::unique_ptr<ros::AsyncSpinner> watchdog_spinner_;
  // Closed ticks waiting to be announced (failure notices, world state, tick report), in order.
  std::thread notifier_;
  std::mutex notify_mutex_;
  std::condition_variable notify_cv_;
  std::deque<TickOutcome> to_announce_;
  bool stop_notifier_ = false;  // guarded by notify_mutex_
  // Shared with the watchdog thread: the referee, the progress time and the ready flag are
  // touched under mutex_, which is never held during a service call.
  std::mutex mutex_;
  ros::WallTime last_progress_;
  bool ready_ = false;
  std::atomic<bool> finished_{false};
  std::atomic<int> exit_code_{0};
};

}  // namespace glocal_environment
