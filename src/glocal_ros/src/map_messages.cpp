#include "glocal_ros/map_messages.h"

namespace glocal_ros {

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
