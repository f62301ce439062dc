#include <ros/ros.h>

#include "glocal_environment/relay_node.h"
#include "glocal_ros/params.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "relay");
  ros::NodeHandle nh, nh_private("~");
  try {
    glocal_environment::RelayNode node(nh, nh_private);
    ros::spin();
    return 0;
  } catch (const std::exception& e) {
    ROS_FATAL("relay: %s", e.what());
    return glocal_ros::kBadInputExit;
  }
}
