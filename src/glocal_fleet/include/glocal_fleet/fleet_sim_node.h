#pragma once
// fleet_sim_node: the fleet stand-in (fleet_sim.h) behind the ROS navigation interface, for the
// tests of GLocal's navigation mode (docs/robots.md). Per robot of the mission: an actionlib
// move_base_msgs/MoveBaseAction server on <robot>/move_base (goals in frame map; a new goal
// preempts the active one, a cancel stops the robot), its pose on tf (map -> <robot>/base_footprint)
// and nav_msgs/Odometry on <robot>/odom (frame map: the stand-in has no odometry drift). Robots
// move in wall time, stepped at fleet/rate_hz. A test stand-in, not a simulator of physics.
#include <actionlib/server/action_server.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <optional>
#include <vector>

#include "glocal_core/mission.h"
#include "glocal_fleet/fleet_sim.h"

namespace glocal_fleet {

class FleetSimNode {
 public:
  FleetSimNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private);

 private:
  using Server = actionlib::ActionServer<move_base_msgs::MoveBaseAction>;
  using Goal = Server::GoalHandle;
  void onGoal(int robot, Goal goal);
  void onCancel(int robot, Goal goal);
  void onStep(const ros::WallTimerEvent& event);
  void publishPoses();

  ros::NodeHandle nh_;
  glocal::Mission mission_;
  std::unique_ptr<FleetSim> sim_;
  std::vector<std::unique_ptr<Server>> servers_;  // by robot (mission agent index)
  std::vector<std::optional<Goal>> active_;       // the goal each robot drives to
  std::vector<ros::Publisher> odom_pub_;
  tf2_ros::TransformBroadcaster tf_;
  ros::WallTimer step_timer_;
  ros::WallTime last_step_;
  double time_scale_ = 1.0;  // simulated seconds per wall second (the run's time_scale)
};

}  // namespace glocal_fleet
