#include "glocal_agent/agent_node_outputs.h"

#include <cmath>

#include <glocal_msgs/NavigationEvent.h>

#include "glocal_agent/agent_messages.h"
#include "glocal_core/travel.h"
#include "glocal_ros/map_messages.h"

namespace glocal_agent {

RobotOutputs::RobotOutputs(ros::NodeHandle& nh, const glocal::Mission& mission, const std::string& robot,
                           const glocal::RunConfig& run)
    : mission_(mission),
      robot_(robot),
      state_pub_(nh.advertise<glocal_msgs::AgentState>("agent_state", mission.agents.size() * 2, /*latch=*/true)),
      route_pub_(nh.advertise<nav_msgs::Path>(robot + "/route", 1, /*latch=*/true)) {
  if (run.motion != glocal::Motion::Navigation) return;
  const glocal::Vec2 start = mission.agents.at(mission.agentIndex(robot)).position;
  navigation_ = std::make_unique<NavigationClient>(nh, robot, start, run.goal_failures, run.pose_timeout_s);
  event_pub_ = nh.advertise<glocal_msgs::NavigationEvent>("navigation_events",
                                                          8 * mission.agents.size());  // shared: agent_node.cpp
}

void RobotOutputs::publish(const StateReport& state) {
  std::lock_guard<std::mutex> lock(mutex_);
  state_pub_.publish(stateToMsg(mission_, robot_, state));
  const ros::Time now = ros::Time::now();
  if (navigation_) {
    drive(state);
  } else {
    publishPose(state, now);
  }
  if (route_pub_.getNumSubscribers() == 0) return;
  nav_msgs::Path path;
  path.header.stamp = now;
  path.header.frame_id = "map";
  for (const glocal::Vec2& p : glocal::routeWaypoints(mission_, state.position, state.allocated)) {
    geometry_msgs::PoseStamped at;
    at.header = path.header;
    at.pose.position.x = p.x;
    at.pose.position.y = p.y;
    at.pose.orientation.w = 1.0;
    path.poses.push_back(at);
  }
  route_pub_.publish(path);
}

void RobotOutputs::drive(const StateReport& state) {
  if (halted_) return;
  navigation_->pursue(state.goal);
  glocal_msgs::NavigationEvent event;
  event.agent = robot_;
  event.tick = state.tick;
  for (int task : state.blocked_now) {
    event.kind = "blocked";
    event.task = mission_.tasks[task].name;
    event.why = navigation_->lastFailure();
    ROS_WARN("%s: could not reach %s (%s); the others negotiate it", robot_.c_str(), event.task.c_str(),
             event.why.c_str());
    event_pub_.publish(event);
  }
  if (const std::optional<std::string> why = navigation_->robotFailed()) {
    event.kind = "robot";
    event.task.clear();
    event.why = *why;
    ROS_ERROR("%s: the robot failed: %s", robot_.c_str(), why->c_str());
    event_pub_.publish(event);
  }
}

void RobotOutputs::publishPose(const StateReport& state, const ros::Time& now) {
  const glocal::Vec2& position = state.position;
  const std::vector<int>& route = state.allocated;
  if (moved_once_ && (position.x != last_.x || position.y != last_.y)) {
    yaw_ = std::atan2(position.y - last_.y, position.x - last_.x);
  } else if (!moved_once_ && !route.empty()) {
    // Before the first move: facing the way to its first task.
    const auto way = glocal::travelWaypoints(mission_.travel(), position, mission_.tasks[route.front()].position);
    if (!way.empty()) yaw_ = std::atan2(way.front().y - position.y, way.front().x - position.x);
  }
  moved_once_ = true;
  last_ = position;
  tf_.sendTransform(glocal_ros::robotPoseMsg(robot_, position, yaw_, now));
}

}  // namespace glocal_agent
