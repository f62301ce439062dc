#pragma once
// What the agents tell the environment besides their states, in wall time (docs/design.md §16,
// docs/robots.md):
// - on `tick_report`, each agent's report that its negotiation of a round is over — the report
//   that holds the clock in lockstep — for the session, whose Referee keeps the round's task
//   locks and its repair open until every agent told has reported (or left);
// - with motion: navigation, on `navigation_events`, a task the robot's navigation could not
//   reach (EnvironmentSession::taskBlocked) and the robot's failure (`robot_failed`: the node
//   declares the agent failed, cause navigation).
// Each is taken only from the agent's own node (glocal_ros/senders.h).
#include <glocal_msgs/NavigationEvent.h>
#include <glocal_msgs/TickReport.h>
#include <ros/ros.h>

#include <functional>
#include <string>

#include "glocal_core/mission.h"
#include "glocal_environment/environment_session.h"
#include "glocal_ros/senders.h"

namespace glocal_environment {

class AgentEventListener {
 public:
  using RobotFailed = std::function<void(int agent, const std::string& why)>;
  AgentEventListener(ros::NodeHandle& nh, const glocal::Mission& mission, EnvironmentSession& session, bool navigation,
                     RobotFailed robot_failed);
  // Every link is up: tick_report from every agent, navigation_events too with motion: navigation.
  bool linked(std::size_t agents) const;

 private:
  void onReport(const ros::MessageEvent<const glocal_msgs::TickReport>& event);
  void onNavigation(const ros::MessageEvent<const glocal_msgs::NavigationEvent>& event);
  int fromAgent(const std::string& caller, const std::string& agent) const;  // its index, or -1

  const glocal::Mission& mission_;
  EnvironmentSession& session_;
  glocal_ros::Senders senders_;
  RobotFailed robot_failed_;
  ros::Subscriber report_sub_, navigation_sub_;
};

}  // namespace glocal_environment
