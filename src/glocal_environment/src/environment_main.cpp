#include <ros/ros.h>

#include "glocal_environment/environment_node.h"
#include "glocal_ros/params.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "environment");
  ros::NodeHandle nh, nh_private("~");
  try {
    glocal_environment::EnvironmentNode node(nh, nh_private);
    ros::spin();
    return node.exitCode();
  } catch (const std::exception& e) {
    ROS_FATAL("environment: %s", e.what());
    return glocal_ros::kBadInputExit;
  }
}
