#include "glocal_environment/relay_node.h"

#include "glocal_ros/params.h"

namespace glocal_environment {

RelayNode::RelayNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private) : nh_(nh) {
  (void)nh_private;
  const glocal::Mission mission = glocal_ros::loadMissionParam(nh);
  const std::size_t n = mission.agents.size();
  // Queues hold a whole round: every agent may answer every request of a round at once.
  const std::uint32_t queue = static_cast<std::uint32_t>(n * 16);
  help_out_ = nh_.advertise<glocal_msgs::HelpRequest>("help_request", queue);
  replies_seen_ = nh_.advertise<glocal_msgs::WillingnessReply>("willingness_reply", queue);
  for (const auto& a : mission.agents) {
    reply_to_[a.name] = nh_.advertise<glocal_msgs::WillingnessReply>(a.name + "/willingness_reply", queue);
  }
  const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
  help_in_ = nh_.subscribe("to_relay/help_request", queue, &RelayNode::onHelpRequest, this, fast);
  reply_in_ = nh_.subscribe("to_relay/willingness_reply", queue, &RelayNode::onReply, this, fast);
  ROS_INFO("relay: help requests and willingness replies of %zu agents", n);
}

void RelayNode::onHelpRequest(const glocal_msgs::HelpRequest::ConstPtr& request) { help_out_.publish(request); }

void RelayNode::onReply(const glocal_msgs::WillingnessReply::ConstPtr& reply) {
  const auto to = reply_to_.find(reply->requester);
  if (to == reply_to_.end()) {
    ROS_WARN_THROTTLE(5.0, "relay: dropping a reply from '%s' to '%s', not an agent of the mission",
                      reply->responder.c_str(), reply->requester.c_str());
    return;
  }
  to->second.publish(reply);
  replies_seen_.publish(reply);
}

}  // namespace glocal_environment
