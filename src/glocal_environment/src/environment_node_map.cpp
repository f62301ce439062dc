#include "glocal_core/grid_travel.h"
#include "glocal_environment/environment_node.h"
#include "glocal_ros/map_messages.h"

namespace glocal_environment {

ros::Publisher advertiseMap(ros::NodeHandle& nh, const glocal::Mission& mission) {
  if (!mission.map) return {};
  return advertiseLatched(nh, "map", glocal_ros::occupancyGridMsg(mission.map->asRead(), ros::Time::now()));
}

bool writeResultFile(const std::string& path, const std::string& yaml) {
  if (path.empty()) return true;
  try {
    writeResult(path, yaml);
    return true;
  } catch (const std::exception& e) {
    ROS_FATAL("environment: %s", e.what());
    return false;
  }
}

}  // namespace glocal_environment
