#include "glocal_fleet/fleet_sim_node.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>

#include <cmath>

#include "glocal_ros/map_messages.h"
#include "glocal_ros/params.h"

namespace glocal_fleet {

FleetSimNode::FleetSimNode(ros::NodeHandle& nh, ros::NodeHandle& /*nh_private*/) : nh_(nh) {
  mission_ = glocal_ros::loadMissionParam(nh);
  const double rate_hz = glocal_ros::requireDouble(nh, "fleet/rate_hz");
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    throw std::invalid_argument("fleet/rate_hz = " + std::to_string(rate_hz) + ": must be a rate > 0 Hz");
  }
  // The run's time_scale (config/system.yaml): with time: wall the whole world runs that much faster.
  time_scale_ = glocal_ros::requireDouble(nh, "time_scale");
  if (!(time_scale_ > 0.0) || !std::isfinite(time_scale_)) {
    throw std::invalid_argument("time_scale = " + std::to_string(time_scale_) + ": must be > 0");
  }
  std::vector<Fault> faults;
  for (const std::string& text : glocal_ros::requireStringList(nh, "fleet/faults")) {
    try {
      faults.push_back(parseFault(mission_, text));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("fleet/faults: ") + e.what());
    }
  }
  sim_ = std::make_unique<FleetSim>(mission_, faults);
  active_.resize(mission_.agents.size());
  for (std::size_t r = 0; r < mission_.agents.size(); ++r) {
    const std::string& robot = mission_.agents[r].name;
    const int i = static_cast<int>(r);
    servers_.push_back(std::make_unique<Server>(
        nh_, robot + "/move_base", [this, i](Goal g) { onGoal(i, g); }, [this, i](Goal g) { onCancel(i, g); }, false));
    servers_.back()->start();
    odom_pub_.push_back(nh_.advertise<nav_msgs::Odometry>(robot + "/odom", 10));
  }
  last_step_ = ros::WallTime::now();
  step_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / rate_hz), &FleetSimNode::onStep, this);
  publishPoses();
  ROS_INFO("fleet_sim: %zu robots serving move_base, %zu faults to inject, stepped at %.1f Hz, time scale %.1f",
           mission_.agents.size(), faults.size(), rate_hz, time_scale_);
}

void FleetSimNode::onGoal(int robot, Goal goal) {
  const auto& target = goal.getGoal()->target_pose;
  std::string why;
  if (!target.header.frame_id.empty() && target.header.frame_id != "map") {
    why = "goals must be in frame map, not " + target.header.frame_id;
  } else if (!sim_->setGoal(robot, {target.pose.position.x, target.pose.position.y}, why)) {
    // why says it
  } else {
    // A new goal preempts the one the robot drove to (move_base's rule).
    if (active_[robot]) active_[robot]->setCanceled(move_base_msgs::MoveBaseResult(), "preempted by a new goal");
    goal.setAccepted();
    active_[robot] = goal;
    return;
  }
  ROS_WARN("fleet_sim: %s refused a goal: %s", mission_.agents[robot].name.c_str(), why.c_str());
  goal.setRejected(move_base_msgs::MoveBaseResult(), why);
}

void FleetSimNode::onCancel(int robot, Goal goal) {
  if (active_[robot] && *active_[robot] == goal) {
    sim_->cancel(robot);
    active_[robot].reset();
  }
  goal.setCanceled(move_base_msgs::MoveBaseResult(), "cancelled");
}

void FleetSimNode::onStep(const ros::WallTimerEvent&) {
  const ros::WallTime now = ros::WallTime::now();
  const double dt = (now - last_step_).toSec() * time_scale_;  // simulated seconds
  last_step_ = now;
  for (const GoalEvent& e : sim_->step(dt)) {
    if (!active_[e.robot]) continue;
    if (e.end == GoalEnd::Succeeded) {
      active_[e.robot]->setSucceeded(move_base_msgs::MoveBaseResult(), "arrived");
    } else {
      ROS_WARN("fleet_sim: %s aborted its goal: %s", mission_.agents[e.robot].name.c_str(), e.why.c_str());
      active_[e.robot]->setAborted(move_base_msgs::MoveBaseResult(), e.why);
    }
    active_[e.robot].reset();
  }
  publishPoses();
}

// A robot whose pose froze publishes nothing more: its tf and odometry stop updating.
void FleetSimNode::publishPoses() {
  const ros::Time stamp = ros::Time::now();
  for (std::size_t r = 0; r < sim_->size(); ++r) {
    const int i = static_cast<int>(r);
    if (sim_->poseFrozen(i)) continue;
    const glocal::Vec2 p = sim_->reportedPose(i);
    const geometry_msgs::TransformStamped pose =
        glocal_ros::robotPoseMsg(mission_.agents[r].name, p, sim_->reportedYaw(i), stamp);
    tf_.sendTransform(pose);
    nav_msgs::Odometry odom;
    odom.header = pose.header;
    odom.child_frame_id = pose.child_frame_id;
    odom.pose.pose.position.x = p.x;
    odom.pose.pose.position.y = p.y;
    odom.pose.pose.orientation = pose.transform.rotation;
    odom.twist.twist.linear.x = sim_->speedNow(i) * time_scale_;  // per wall second
    odom_pub_[r].publish(odom);
  }
}

}  // namespace glocal_fleet
