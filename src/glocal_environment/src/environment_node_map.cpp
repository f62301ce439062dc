#include "glocal_core/grid_travel.h"
#include "glocal_environment/environment_messages.h"
#include "glocal_environment/environment_node.h"

namespace glocal_environment {

ros::Publisher advertiseMap(ros::NodeHandle& nh, const glocal::Mission& mission) {
  if (!mission.map) return {};
  return advertiseLatched(nh, "map", occupancyGridMsg(mission.map->asRead()));
}

}  // namespace glocal_environment
