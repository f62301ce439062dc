// The environment node's handling of real faults (docs/faults.md, docs/design.md §10) and its
// announcements: liveness links kept busy and judged on the watchdog's thread (LivenessMonitor),
// an agent that stopped taking part declared failed (session, clock), the follow-up of a
// re-plan whose requester died, and, on the notifier thread, each closed tick's notices.
#include <glocal_msgs/Heartbeat.h>
#include <glocal_msgs/RequestReplan.h>
#include <glocal_msgs/TickReport.h>

#include "glocal_environment/environment_messages.h"
#include "glocal_environment/environment_node.h"
#include "glocal_environment/orphaned_replan.h"
#include "glocal_ros/node_main.h"
#include "glocal_ros/service_call.h"

namespace glocal_environment {

void EnvironmentNode::onHeartbeat(const ros::MessageEvent<const glocal_msgs::Heartbeat>& event) {
  const std::string& agent = event.getMessage()->agent;
  if (!senders_.isAgent(event.getPublisherName(), agent)) {
    GLOCAL_REFUSED("environment: refused a heartbeat of '%s' from %s", agent.c_str(), event.getPublisherName().c_str());
    return;
  }
  liveness_->heartbeat(mission_.agentIndex(agent), ros::WallTime::now().toSec());
}

// Watchdog thread, every 0.1 s: keep every liveness link busy (a write to a dead peer is what
// drops the link), then look for agents whose link dropped or who went silent.
void EnvironmentNode::checkLiveness(const ros::WallTimerEvent&) {
  // A link dropping in a shutdown is no crash.
  if (session_->finished() || !ros::ok() || glocal_ros::signalled()) return;
  glocal_msgs::Heartbeat ping;
  ping.agent = kEnvironment;
  const std::vector<bool> out = session_->brokenAgents();
  std::vector<bool> linked(out.size(), false);
  for (std::size_t a = 0; a < out.size(); ++a) {
    if (out[a]) continue;
    liveness_pub_[a].publish(ping);
    linked[a] = liveness_pub_[a].getNumSubscribers() > 0;
  }
  const auto failed = liveness_->check(linked, out, session_->ready(), ros::WallTime::now().toSec());
  for (const LivenessMonitor::Verdict& f : failed) {
    if (ros::ok() && !glocal_ros::signalled()) declareFailed(f.agent, f.cause, f.why);
  }
}

void EnvironmentNode::declareFailed(int agent, FailureCause cause, const std::string& why) {
  const std::optional<Departure> left = session_->agentLeft(agent, cause);
  if (!left) return;
  const std::uint32_t tick = left->tick;
  if (left->before_start) {
    glocal_msgs::Departures departures;
    departures.agents = left->gone_before_start;
    departures_pub_.publish(departures);
  }
  const std::string& name = mission_.agents[agent].name;
  ROS_WARN("environment: %s failed (%s: %s) while tick %u was being collected", name.c_str(), glocal_environment::name(cause),
           why.c_str(), tick);
  // The clock must stop waiting for it too: it leaves the barrier, whatever tick it was in.
  publishReport(name, tick, glocal_msgs::TickReport::LEAVING);
  if (const auto orphaned = left->orphaned_replan) {
    ROS_WARN("environment: %s held the planner lock for the re-plan of tick %u; following it up", name.c_str(), *orphaned);
    if (replan_follower_.joinable()) replan_follower_.join();  // at most one: the planner lock is one
    replan_follower_ = std::thread([this, tick = *orphaned] {
      OrphanedReplan follower(*session_, [this](std::uint32_t t) { return requestOrphanedReplan(t); });
      if (follower.follow(tick, replan_retry_)) tryProcess();
    });
  }
  tryProcess();
}

bool EnvironmentNode::requestOrphanedReplan(std::uint32_t tick) {
  glocal_msgs::RequestReplan call;
  call.request.requester = kEnvironment;
  call.request.tick = tick;
  return glocal_ros::callWithTimeout(nh_, "request_replan", call, 10.0) == glocal_ros::CallResult::Ok &&
         call.response.accepted;
}

// The report closes the tick for the clock; it names the agents told of this tick's notice, which
// negotiate once the world state is in and hold the clock until they report (TickBarrier).
void EnvironmentNode::announce(const TickOutcome& out) {
  std::vector<std::string> told;
  if (out.failed_agent || out.allocation_round) told = notifyFailure(out);  // may wait on a hung agent: no lock held
  if (session_->finished()) return;
  publishWorld(out.tick);
  publishReport(kEnvironment, out.tick, glocal_msgs::TickReport::UPDATE, told);
}

std::vector<std::string> EnvironmentNode::notifyFailure(const TickOutcome& out) {
  const std::string line = session_->noticeLine(out);
  if (out.allocation_round) {
    ROS_INFO("environment: %s", line.c_str());
  } else {
    ROS_WARN("environment: %s", line.c_str());
    failure_pub_.publish(failureNotice(mission_, out));
  }
  return notifyEach(session_->noticeOrder(out), out);
}

// Returns the agents the notice may have reached: only they know of it, so only they will report.
std::vector<std::string> EnvironmentNode::notifyEach(const std::vector<int>& order, const TickOutcome& out) {
  std::vector<std::string> told;
  glocal_msgs::NotifyFailure notice;  // the same request for everybody
  notice.request = noticeRequest(mission_, out);
  for (int a : order) {
    if (session_->finished()) return told;  // the watchdog ended the run
    glocal_msgs::NotifyFailure call = notice;
    // Bounded: an agent that hangs meanwhile is found by the liveness check, not waited for.
    const auto r =
        glocal_ros::callWithTimeout(nh_, mission_.agents[a].name + "/notify_failure", call, params_.agent_timeout_s);
    if (r != glocal_ros::CallResult::Ok) {
      ROS_ERROR("environment: could not notify %s of the failure (%s)", mission_.agents[a].name.c_str(),
                r == glocal_ros::CallResult::TimedOut ? "no answer" : "call failed");
    }
    // A call that timed out may still have been delivered: awaited too (a hung agent is found
    // by the liveness check and leaves the barrier). One that failed never reached the agent.
    if (r != glocal_ros::CallResult::Failed) told.push_back(mission_.agents[a].name);
  }
  return told;
}

}  // namespace glocal_environment
