#include <ros/ros.h>

#include "glocal_planner/planner_node.h"
#include "glocal_ros/params.h"
#include "glocal_ros/xmlrpc_backlog.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "planner");
  ros::NodeHandle nh, nh_private("~");
  glocal_ros::widenXmlRpcBacklog();  // before any peer knows this node: no 1 s retries at start-up
  try {
    glocal_planner::PlannerNode node(nh, nh_private);
    ros::spin();
    return node.exitCode();
  } catch (const std::exception& e) {
    ROS_FATAL("planner: %s", e.what());
    return glocal_ros::kBadInputExit;
  }
}
