#pragma once
// A grid map (glocal_core/grid_map.h) as map_server publishes one: nav_msgs/OccupancyGrid in frame
// `map`, row-major from row 0 at the bottom (the origin's row, as in the core), 0 free and 100 not
// free (the reader counts unknown cells as not free, so they are 100 too).
#include <nav_msgs/OccupancyGrid.h>
#include <ros/time.h>

#include "glocal_core/grid_map.h"

namespace glocal_ros {

nav_msgs::OccupancyGrid occupancyGridMsg(const glocal::GridMap& map, const ros::Time& stamp);

}  // namespace glocal_ros
