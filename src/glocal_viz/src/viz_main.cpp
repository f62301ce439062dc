#include <ros/ros.h>

#include "glocal_ros/params.h"
#include "glocal_ros/xmlrpc_backlog.h"
#include "glocal_viz/viz_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "viz");
  ros::NodeHandle nh, nh_private("~");
  glocal_ros::widenXmlRpcBacklog();  // before any peer knows this node: no 1 s retries at start-up
  try {
    glocal_viz::VizNode node(nh, nh_private);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("viz: %s", e.what());
    return glocal_ros::kBadInputExit;
  }
  return 0;
}
