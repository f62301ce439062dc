#pragma once
// motion: navigation (docs/robots.md): an agent's link to its robot's navigation — goals to the
// robot's move_base action (move_base_msgs/MoveBaseAction on <robot>/move_base, frame map) through
// actionlib, its pose from tf2 (map -> <robot>/base_footprint). The agent's tick reads sample():
// the pose and the outcome of the last goal that ended (RouteExecutor::advanceNavigated turns a
// success into work on site and a failure into a blocked task); after the tick, pursue() sends the
// goal the route wants — a new goal preempts the robot's current one, no goal cancels it. The
// action's outcome is the truth about the robot: RobotWatch judges whether it failed
// (robotFailed(): once).
#include <actionlib/client/simple_action_client.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "glocal_agent/robot_watch.h"
#include "glocal_agent/route_executor.h"
#include "glocal_core/mission.h"

namespace glocal_agent {

class NavigationClient {
 public:
  NavigationClient(ros::NodeHandle& nh, const std::string& robot, glocal::Vec2 start, int goal_failures,
                   double pose_timeout_s);
  // The action client (and its spinner thread, which calls onDone) goes first.
  ~NavigationClient() { action_.reset(); }
  NavigationClient(const NavigationClient&) = delete;
  NavigationClient& operator=(const NavigationClient&) = delete;

  // The robot's move_base is up and tf has its pose.
  bool connected() const {
    return action_->isServerConnected() && tf_buffer_.canTransform("map", robot_ + "/base_footprint", ros::Time(0));
  }
  // The pose (the start position until tf has one) and the last goal's outcome.
  NavigationSample sample();
  // Drive to `goal` (a new goal when it differs from the one sent last), or stand still (none).
  void pursue(const std::optional<glocal::Vec2>& goal);
  // Why the robot failed, the first time this is asked after it did; then never again.
  std::optional<std::string> robotFailed();
  // The text of the last goal that failed (for the log and the environment).
  std::string lastFailure();

 private:
  using Client = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;
  void onDone(const glocal::Vec2& goal, const actionlib::SimpleClientGoalState& state);

  std::string robot_;
  std::unique_ptr<Client> action_;  // its own spinner thread: results come while a tick waits
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_{tf_buffer_};
  std::mutex mutex_;  // the tick, the negotiation worker (states go out from both) and the action's thread
  glocal::Vec2 pose_;
  RobotWatch watch_;
  std::optional<glocal::Vec2> goal_;  // the goal sent last and not ended
  std::optional<glocal::Vec2> reached_, failed_;
  std::string last_failure_;
  bool failure_told_ = false;
};

}  // namespace glocal_agent
