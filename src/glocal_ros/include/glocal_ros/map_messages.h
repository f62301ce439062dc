#pragma once
// A grid map (glocal_core/grid_map.h) as map_server publishes one: nav_msgs/OccupancyGrid in frame
// `map`, row-major from row 0 at the bottom (the origin's row, as in the core), 0 free and 100 not
// free (the reader counts unknown cells as not free, so they are 100 too).
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/time.h>

#include <string>

#include "glocal_core/grid_map.h"

namespace glocal_ros {

nav_msgs::OccupancyGrid occupancyGridMsg(const glocal::GridMap& map, const ros::Time& stamp);

// A robot's pose as the standard tf frame: map -> <robot>/base_footprint (REP 105), heading `yaw`
// [rad] about z. The agents (simulated motion) and the fleet stand-in both publish it.
geometry_msgs::TransformStamped robotPoseMsg(const std::string& robot, const glocal::Vec2& position, double yaw,
                                             const ros::Time& stamp);

}  // namespace glocal_ros
