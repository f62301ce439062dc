#include "glocal_core/grid_travel.h"
#include "glocal_environment/environment_node.h"
#include "glocal_ros/map_messages.h"

namespace glocal_environment {

ros::Publisher advertiseMap(ros::NodeHandle& nh, const glocal::Mission& mission) {
  if (!mission.map) return {};
  return advertiseLatched(nh, "map", glocal_ros::occupancyGridMsg(mission.map->asRead(), ros::Time::now()));
}

}  // namespace glocal_environment
