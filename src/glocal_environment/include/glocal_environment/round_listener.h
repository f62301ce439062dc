#pragma once
// Wall time (system `time: wall`, docs/design.md §16): the environment hears, on `tick_report`,
// each agent's report that its negotiation of a round is over — the report that holds the clock
// in lockstep — and gives it to the session, whose Referee keeps the round's task locks and its
// repair open until every agent told has reported (or left). Taken only from the agent's own
// node (glocal_ros/senders.h).
#include <glocal_msgs/TickReport.h>
#include <ros/ros.h>

#include "glocal_core/mission.h"
#include "glocal_environment/environment_session.h"
#include "glocal_ros/senders.h"

namespace glocal_environment {

class RoundListener {
 public:
  RoundListener(ros::NodeHandle& nh, const glocal::Mission& mission, EnvironmentSession& session);
  // Links to tick_report publishers (the agents' and the environment's own).
  std::uint32_t publishers() const { return sub_.getNumPublishers(); }

 private:
  void onReport(const ros::MessageEvent<const glocal_msgs::TickReport>& event);

  const glocal::Mission& mission_;
  EnvironmentSession& session_;
  glocal_ros::Senders senders_;
  ros::Subscriber sub_;
};

}  // namespace glocal_environment
