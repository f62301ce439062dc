#include "glocal_environment/mission_end_node.h"

#include <csignal>

#include "glocal_ros/node_main.h"

namespace glocal_environment {

MissionEndNode::MissionEndNode(ros::NodeHandle& nh, ros::NodeHandle& /*nh_private*/) : nh_(nh) {
  result_sub_ = nh_.subscribe("mission_result", 1, &MissionEndNode::onResult, this);
  // A signal handler may only set a flag (glocal_ros::signalled): polled here.
  signal_timer_ = nh_.createWallTimer(ros::WallDuration(0.02), &MissionEndNode::watchSignal, this);
}

void MissionEndNode::onResult(const ros::MessageEvent<const glocal_msgs::MissionResult>& event) {
  if (!senders_.is(event.getPublisherName(), "environment")) {
    GLOCAL_REFUSED("mission_end: refused a mission result from %s", event.getPublisherName().c_str());
    return;
  }
  const std::string& aborted = event.getMessage()->aborted;
  ROS_INFO("mission_end: the mission %s; ending the launch", aborted.empty() ? "is complete" : "ended early");
  endIn(kResultGraceS);
}

void MissionEndNode::watchSignal(const ros::WallTimerEvent&) {
  if (!glocal_ros::signalled()) return;
  signal_timer_.stop();
  endIn(kSignalGraceS);
}

void MissionEndNode::endIn(double seconds) {
  if (end_timer_.isValid()) return;  // already ending
  end_timer_ = nh_.createWallTimer(
      ros::WallDuration(seconds), [](const ros::WallTimerEvent&) { ros::shutdown(); }, /*oneshot=*/true);
}

}  // namespace glocal_environment

int main(int argc, char** argv) {
  // SIGINT and SIGTERM handled here, not by roscpp: see kSignalGraceS.
  ros::init(argc, argv, "mission_end", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, glocal_ros::noteSignal);
  std::signal(SIGTERM, glocal_ros::noteSignal);
  ros::NodeHandle nh, nh_private("~");
  glocal_environment::MissionEndNode node(nh, nh_private);
  ros::spin();
  return 0;
}
