#include "glocal_environment/environment_node_notices.h"

#include <glocal_msgs/FailureNotice.h>
#include <glocal_msgs/NotifyFailure.h>

#include "glocal_environment/environment_messages.h"
#include "glocal_ros/service_call.h"

namespace glocal_environment {

NoticeSender::NoticeSender(ros::NodeHandle nh, const glocal::Mission& mission, const EnvironmentSession& session,
                           double timeout_s)
    : nh_(nh), mission_(mission), session_(session), timeout_s_(timeout_s) {
  failure_pub_ = nh_.advertise<glocal_msgs::FailureNotice>("failure", 8, /*latch=*/true);
}

std::vector<std::string> NoticeSender::tell(const TickOutcome& out) {
  const std::string line = session_.noticeLine(out);
  if (out.allocation_round) {
    ROS_INFO("environment: %s", line.c_str());
  } else {
    ROS_WARN("environment: %s", line.c_str());
    failure_pub_.publish(failureNotice(mission_, out));
  }
  return callEach(out);
}

std::vector<std::string> NoticeSender::callEach(const TickOutcome& out) {
  glocal_msgs::NotifyFailure notice;  // the same request for everybody
  notice.request = noticeRequest(mission_, out);
  const std::vector<int> told = session_.tellInOrder(out, [&](int a) {
    glocal_msgs::NotifyFailure call = notice;
    const auto r = glocal_ros::callWithTimeout(nh_, mission_.agents[a].name + "/notify_failure", call, timeout_s_);
    if (r == glocal_ros::CallResult::Ok) return EnvironmentSession::Delivery::Answered;
    ROS_ERROR("environment: could not notify %s of the failure (%s)", mission_.agents[a].name.c_str(),
              r == glocal_ros::CallResult::TimedOut ? "no answer" : "call failed");
    return r == glocal_ros::CallResult::TimedOut ? EnvironmentSession::Delivery::Unanswered
                                                 : EnvironmentSession::Delivery::Failed;
  });
  std::vector<std::string> names;
  for (int a : told) names.push_back(mission_.agents[a].name);
  return names;
}

}  // namespace glocal_environment
