#pragma once
// How the environment tells the agents of a closed tick's failure or allocation round (paper
// section VI.A): the notice on the latched `failure` topic (for bags and the viz), then each agent
// of the session's notice order by its notify_failure service, one call at a time, each bounded
// by agent_timeout_s (an agent that hangs meanwhile is found by the liveness check, not waited
// for). Runs on the environment's notifier thread: it may wait on a hung agent, holding no lock.
#include <ros/ros.h>

#include <string>
#include <vector>

#include "glocal_core/mission.h"
#include "glocal_environment/environment_session.h"

namespace glocal_environment {

class NoticeSender {
 public:
  NoticeSender(ros::NodeHandle nh, const glocal::Mission& mission, const EnvironmentSession& session, double timeout_s);
  // The agents the notice may have reached: only their reports are awaited.
  std::vector<std::string> tell(const TickOutcome& out);

 private:
  std::vector<std::string> callEach(const TickOutcome& out);

  ros::NodeHandle nh_;
  const glocal::Mission& mission_;
  const EnvironmentSession& session_;
  double timeout_s_;
  ros::Publisher failure_pub_;
};

}  // namespace glocal_environment
