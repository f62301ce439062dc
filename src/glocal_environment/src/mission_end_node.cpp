#include "glocal_environment/mission_end_node.h"

#include "glocal_ros/node_main.h"

namespace glocal_environment {

MissionEndNode::MissionEndNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private) : nh_(nh) {
  (void)nh_private;
  result_sub_ = nh_.subscribe("mission_result", 1, &MissionEndNode::onResult, this);
}

void MissionEndNode::onResult(const ros::MessageEvent<const glocal_msgs::MissionResult>& event) {
  if (!senders_.is(event.getPublisherName(), "environment")) {
    GLOCAL_REFUSED("mission_end: refused a mission result from %s", event.getPublisherName().c_str());
    return;
  }
  const std::string& aborted = event.getMessage()->aborted;
  ROS_INFO("mission_end: the mission %s; ending the launch", aborted.empty() ? "is complete" : "ended early");
  ros::shutdown();
}

}  // namespace glocal_environment

int main(int argc, char** argv) {
  return glocal_ros::runNode<glocal_environment::MissionEndNode>(argc, argv, "mission_end");
}
