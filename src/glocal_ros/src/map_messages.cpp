#include "glocal_ros/map_messages.h"

#include <cmath>

namespace glocal_ros {

geometry_msgs::TransformStamped robotPoseMsg(const std::string& robot, const glocal::Vec2& position, double yaw,
                                             const ros::Time& stamp) {
  geometry_msgs::TransformStamped pose;
  pose.header.stamp = stamp;
  pose.header.frame_id = "map";
  pose.child_frame_id = robot + "/base_footprint";
  pose.transform.translation.x = position.x;
  pose.transform.translation.y = position.y;
  pose.transform.rotation.z = std::sin(yaw / 2.0);
  pose.transform.rotation.w = std::cos(yaw / 2.0);
  return pose;
}

nav_msgs::OccupancyGrid occupancyGridMsg(const glocal::GridMap& map, const ros::Time& stamp) {
  nav_msgs::OccupancyGrid msg;
  msg.header.frame_id = "map";
  msg.header.stamp = stamp;
  msg.info.map_load_time = stamp;
  msg.info.resolution = static_cast<float>(map.resolution);
  msg.info.width = static_cast<std::uint32_t>(map.width);
  msg.info.height = static_cast<std::uint32_t>(map.height);
  msg.info.origin.position.x = map.origin.x;
  msg.info.origin.position.y = map.origin.y;
  msg.info.origin.orientation.w = 1.0;
  msg.data.resize(map.blocked.size());
  for (std::size_t i = 0; i < map.blocked.size(); ++i) msg.data[i] = map.blocked[i] ? 100 : 0;
  return msg;
}

}  // namespace glocal_ros
