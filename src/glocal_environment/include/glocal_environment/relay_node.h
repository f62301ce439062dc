#pragma once
// The radio medium of the help-request protocol (docs/design.md §13 "scale").
//
// Every agent used to publish and subscribe `help_request` and `willingness_reply` itself: n
// publishers times n subscribers, 2 n^2 TCP links to negotiate before tick 0 (19,800 at 100
// agents) and every reply delivered to every agent. Through the relay an agent has four links:
// it publishes `to_relay/help_request` and `to_relay/willingness_reply` (the relay is their one
// subscriber), and hears `help_request` (every request, as before: a broadcast) and
// `<self>/willingness_reply` (the replies to its own requests only). The relay also publishes
// every reply on `willingness_reply`, for observers (rosbag, the viz node, test checkers), at no
// cost when nobody listens. Messages of one sender keep their order (one TCP link, one queue).
#include <glocal_msgs/HelpRequest.h>
#include <glocal_msgs/WillingnessReply.h>
#include <ros/ros.h>

#include <map>
#include <memory>
#include <string>

#include "glocal_ros/link_watch.h"
#include "glocal_ros/senders.h"
#include "glocal_ros/wall_throttle.h"

namespace glocal_environment {

class RelayNode {
 public:
  RelayNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private);

 private:
  void onHelpRequest(const ros::MessageEvent<const glocal_msgs::HelpRequest>& event);
  void onReply(const ros::MessageEvent<const glocal_msgs::WillingnessReply>& event);

  ros::NodeHandle nh_;
  glocal_ros::Senders senders_{nh_};
  ros::Subscriber help_in_, reply_in_;
  ros::Publisher help_out_, replies_seen_;
  std::map<std::string, ros::Publisher> reply_to_;  // requester -> <requester>/willingness_reply
  std::unique_ptr<glocal_ros::LinkWatch> link_watch_;
  ros::WallTimer linked_timer_;
  glocal_ros::WallThrottle drop_log_{5.0};
};

}  // namespace glocal_environment
