#include "glocal_environment/round_listener.h"

namespace glocal_environment {

RoundListener::RoundListener(ros::NodeHandle& nh, const glocal::Mission& mission, EnvironmentSession& session)
    : mission_(mission), session_(session), senders_(nh) {
  // Every agent may end a round's negotiation in the same tick: keep them all.
  const std::size_t queue = (mission.agents.size() + 1) * 4;
  sub_ = nh.subscribe("tick_report", queue, &RoundListener::onReport, this, ros::TransportHints().tcpNoDelay());
}

void RoundListener::onReport(const ros::MessageEvent<const glocal_msgs::TickReport>& event) {
  const glocal_msgs::TickReport& report = *event.getMessage();
  if (report.kind != glocal_msgs::TickReport::UPDATE) return;  // READY, and LEAVING (a departure is a broken agent)
  const int agent = mission_.agentIndex(report.reporter);
  if (agent < 0) return;  // the environment's own, an observer's
  if (!senders_.isAgent(event.getPublisherName(), report.reporter)) {
    GLOCAL_REFUSED("environment: refused a tick report of '%s' from %s", report.reporter.c_str(),
                   event.getPublisherName().c_str());
    return;
  }
  session_.roundReported(agent, report.tick);
}

}  // namespace glocal_environment
