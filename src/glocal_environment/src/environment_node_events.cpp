#include "glocal_environment/environment_node_events.h"

namespace glocal_environment {

AgentEventListener::AgentEventListener(ros::NodeHandle& nh, const glocal::Mission& mission, EnvironmentSession& session,
                                       bool navigation, RobotFailed robot_failed)
    : mission_(mission), session_(session), senders_(nh), robot_failed_(std::move(robot_failed)) {
  // Every agent may end a round's negotiation in the same tick: keep them all.
  const std::size_t queue = (mission.agents.size() + 1) * 4;
  const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
  report_sub_ = nh.subscribe("tick_report", queue, &AgentEventListener::onReport, this, fast);
  if (navigation) {
    navigation_sub_ = nh.subscribe("navigation_events", queue, &AgentEventListener::onNavigation, this, fast);
  }
}

bool AgentEventListener::linked(std::size_t agents) const {
  // tick_report has the environment's own publisher too.
  return report_sub_.getNumPublishers() >= agents && (!navigation_sub_ || navigation_sub_.getNumPublishers() >= agents);
}

int AgentEventListener::fromAgent(const std::string& caller, const std::string& agent) const {
  const int a = mission_.agentIndex(agent);
  if (a >= 0 && senders_.isAgent(caller, agent)) return a;
  GLOCAL_REFUSED("environment: refused a message of '%s' from %s", agent.c_str(), caller.c_str());
  return -1;
}

void AgentEventListener::onReport(const ros::MessageEvent<const glocal_msgs::TickReport>& event) {
  const glocal_msgs::TickReport& report = *event.getMessage();
  if (report.kind != glocal_msgs::TickReport::UPDATE) return;  // READY, and LEAVING (a departure is a broken agent)
  if (mission_.agentIndex(report.reporter) < 0) return;        // the environment's own, an observer's
  const int agent = fromAgent(event.getPublisherName(), report.reporter);
  if (agent >= 0) session_.roundReported(agent, report.tick);
}

void AgentEventListener::onNavigation(const ros::MessageEvent<const glocal_msgs::NavigationEvent>& event) {
  const glocal_msgs::NavigationEvent& e = *event.getMessage();
  const int agent = fromAgent(event.getPublisherName(), e.agent);
  if (agent < 0) return;
  if (e.kind == "robot") {
    robot_failed_(agent, e.why);
    return;
  }
  const int task = mission_.taskIndex(e.task);
  if (e.kind != "blocked" || task < 0) {
    GLOCAL_REFUSED("environment: refused a navigation event '%s' of %s for '%s'", e.kind.c_str(), e.agent.c_str(),
                   e.task.c_str());
    return;
  }
  if (session_.taskBlocked(agent, task, e.tick)) {
    ROS_WARN("environment: %s could not reach %s (%s)", e.agent.c_str(), e.task.c_str(), e.why.c_str());
  }
}

}  // namespace glocal_environment
