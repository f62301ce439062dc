#include <ros/ros.h>

#include "glocal_clock/clock_node.h"
#include "glocal_ros/params.h"
#include "glocal_ros/xmlrpc_backlog.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "clock");
  ros::NodeHandle nh, nh_private("~");
  glocal_ros::widenXmlRpcBacklog();  // before any peer knows this node: no 1 s retries at start-up
  try {
    glocal_clock::ClockNode node(nh, nh_private);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("clock: %s", e.what());
    return glocal_ros::kBadInputExit;
  }
  return 0;
}
