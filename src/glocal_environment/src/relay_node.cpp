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
  // The relay is the subscriber of every agent's requests and replies, so it makes those links:
  // one whose negotiation failed is negotiated again (docs/design.md §10), until both
  // subscriptions have had every agent at once (an agent that dies later stays registered).
  const glocal::RunConfig c = glocal_ros::loadSystemParams(nh);
  link_watch_ = std::make_unique<glocal_ros::LinkWatch>(nh_, c.relink_check_s, "relay");
  link_watch_->watch(help_in_, [this, queue, fast] {
    return nh_.subscribe("to_relay/help_request", queue, &RelayNode::onHelpRequest, this, fast);
  });
  link_watch_->watch(reply_in_, [this, queue, fast] {
    return nh_.subscribe("to_relay/willingness_reply", queue, &RelayNode::onReply, this, fast);
  });
  const std::size_t links = senders_.agentNodes(n);
  linked_timer_ = nh_.createWallTimer(ros::WallDuration(0.1), [this, links](const ros::WallTimerEvent&) {
    if (help_in_.getNumPublishers() < links || reply_in_.getNumPublishers() < links) return;
    link_watch_->stop();
    linked_timer_.stop();
  });
  ROS_INFO("relay: help requests and willingness replies of %zu agents", n);
}

// Relayed only when written by the agent it names: the agents take requests and replies from the
// relay alone, so the relay checks who wrote them (glocal_ros/senders.h).
void RelayNode::onHelpRequest(const ros::MessageEvent<const glocal_msgs::HelpRequest>& event) {
  const auto& request = event.getMessage();
  if (!reply_to_.count(request->requester) || !senders_.isAgent(event.getPublisherName(), request->requester)) {
    GLOCAL_REFUSED("relay: refused a help request of '%s' from %s", request->requester.c_str(),
                   event.getPublisherName().c_str());
    return;
  }
  help_out_.publish(request);
}

void RelayNode::onReply(const ros::MessageEvent<const glocal_msgs::WillingnessReply>& event) {
  const auto& reply = event.getMessage();
  if (!reply_to_.count(reply->responder) || !senders_.isAgent(event.getPublisherName(), reply->responder)) {
    GLOCAL_REFUSED("relay: refused a reply of '%s' from %s", reply->responder.c_str(),
                   event.getPublisherName().c_str());
    return;
  }
  const auto to = reply_to_.find(reply->requester);
  if (to == reply_to_.end()) {
    if (drop_log_.due()) {
      ROS_WARN("relay: dropping a reply from '%s' to '%s', not an agent of the mission", reply->responder.c_str(),
               reply->requester.c_str());
    }
    return;
  }
  to->second.publish(reply);
  replies_seen_.publish(reply);
}

}  // namespace glocal_environment
