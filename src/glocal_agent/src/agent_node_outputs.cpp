#include "glocal_agent/agent_node_outputs.h"

#include <cmath>

#include "glocal_agent/agent_messages.h"
#include "glocal_core/travel.h"
#include "glocal_ros/map_messages.h"

namespace glocal_agent {

RobotOutputs::RobotOutputs(ros::NodeHandle& nh, const glocal::Mission& mission, const std::string& robot)
    : mission_(mission),
      robot_(robot),
      state_pub_(nh.advertise<glocal_msgs::AgentState>("agent_state", mission.agents.size() * 2, /*latch=*/true)),
      route_pub_(nh.advertise<nav_msgs::Path>(robot + "/route", 1, /*latch=*/true)) {}

void RobotOutputs::publish(const StateReport& state) {
  std::lock_guard<std::mutex> lock(mutex_);
  state_pub_.publish(stateToMsg(mission_, robot_, state));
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
  const ros::Time now = ros::Time::now();
  tf_.sendTransform(glocal_ros::robotPoseMsg(robot_, position, yaw_, now));
  if (route_pub_.getNumSubscribers() == 0) return;
  nav_msgs::Path path;
  path.header.stamp = now;
  path.header.frame_id = "map";
  for (const glocal::Vec2& p : glocal::routeWaypoints(mission_, position, route)) {
    geometry_msgs::PoseStamped at;
    at.header = path.header;
    at.pose.position.x = p.x;
    at.pose.position.y = p.y;
    at.pose.orientation.w = 1.0;
    path.poses.push_back(at);
  }
  route_pub_.publish(path);
}

}  // namespace glocal_agent
