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
#include "glocal_ros/conversions.h"
#include "glocal_ros/node_main.h"
#include "glocal_ros/service_call.h"

#include <utility>

namespace glocal_environment {

void EnvironmentNode::onHeartbeat(const ros::MessageEvent<const glocal_msgs::Heartbeat>& event) {
  const std::string& agent = event.getMessage()->agent;
  if (fromAgent(event.getPublisherName(), agent, "a heartbeat"))
    liveness_->heartbeat(mission_.agentIndex(agent), ros::WallTime::now().toSec());
}

// Watchdog thread, every 0.1 s: keep every liveness link busy (a write to a dead peer is what
// drops the link), then look for agents whose link dropped or who went silent.
void EnvironmentNode::checkLiveness(const ros::WallTimerEvent&) {
  // A link dropping in a shutdown is no crash.
  if (session_->finished() || !ros::ok() || glocal_ros::signalled()) return;
  const glocal_msgs::Heartbeat ping = glocal_ros::heartbeat(kEnvironment, 0);

  const std::vector<bool> out = session_->brokenAgents();
  std::vector<bool> linked(out.size(), false);
  for (std::size_t a = 0; a < out.size(); ++a) {
    if (out[a]) continue;
    liveness_pub_[a].publish(ping);
    linked[a] = liveness_pub_[a].getNumSubscribers() > 0;
  }
  // A respawn after tick 0 judges at once: an agent that died while it was down never links
  // again, and is found by its silence (a hang: nothing tells its death from a freeze).
  const bool judging = session_->ready() || (journal_ && session_->ticking());
  const auto failed = liveness_->check(linked, out, judging, ros::WallTime::now().toSec());
  for (const LivenessMonitor::Verdict& f : failed) {
    if (ros::ok() && !glocal_ros::signalled()) declareFailed(f.agent, f.cause, f.why);
  }
}

void EnvironmentNode::declareFailed(int agent, FailureCause cause, const std::string& why) {
  const std::optional<Departure> left = session_->agentLeft(agent, cause);
  if (!left) return;
  const std::uint32_t tick = left->tick;
  if (left->before_start) departures_pub_.publish(departuresMsg(left->gone_before_start));
  const std::string& name = mission_.agents[agent].name;
  ROS_WARN("environment: %s failed (%s: %s) while tick %u was being collected", name.c_str(), glocal_environment::name(cause),
           why.c_str(), tick);
  // The clock must stop waiting for it too: it leaves the barrier, whatever tick it was in.
  publishReport(name, tick, glocal_msgs::TickReport::LEAVING);
  if (const auto orphaned = left->orphaned_replan) {
    ROS_WARN("environment: %s held the planner lock for the re-plan of tick %u; following it up", name.c_str(), *orphaned);
    replan_follower_->follow(*orphaned, params_.replan_retry);
  }
  tryProcess();
}

bool EnvironmentNode::requestOrphanedReplan(std::uint32_t tick) {
  glocal_msgs::RequestReplan call = glocal_ros::replanCall(kEnvironment, tick);
  return glocal_ros::callWithTimeout(nh_, "request_replan", call, 10.0) == glocal_ros::CallResult::Ok &&
         call.response.accepted;
}

void EnvironmentNode::resume() {
  // The clock hears again who left; the last closed tick is announced again — from its notices
  // when they may not all have gone out. A notice, world state or report an agent, the planner or
  // the clock already has is a no-op to it.
  const std::vector<bool> out = session_->brokenAgents();
  for (std::size_t a = 0; a < out.size(); ++a) {
    if (out[a]) publishReport(mission_.agents[a].name, 0, glocal_msgs::TickReport::LEAVING);
  }
  const std::optional<BarrierState> b = session_->barrierState();
  std::optional<TickOutcome> last = std::exchange(journal_->resumed.unannounced, std::nullopt);
  const std::uint32_t tick = last ? last->tick : (b ? b->tick : 0);
  ROS_INFO("environment: resumed after tick %u%s", tick, last ? ", its notices told again" : "");
  if (last) {
    handleClosed(std::move(*last));  // on the notifier, before any later tick
  } else if (b) {
    publishWorld(b->tick);
    publishReport(kEnvironment, b->tick, glocal_msgs::TickReport::UPDATE, b->awaited);
  }
  if (const auto t = journal_->resumed.orphaned_replan) replan_follower_->follow(*t, params_.replan_retry);
  holding_ = false;
  tryProcess();
}

// The report closes the tick for the clock; it names the agents told of this tick's notice, which
// negotiate once the world state is in and hold the clock until they report (TickBarrier).
void EnvironmentNode::announce(const TickOutcome& out) {
  std::vector<std::string> told;
  if (out.failed_agent || out.allocation_round) told = notices_->tell(out);  // may wait on a hung agent: no lock held
  if (session_->finished()) return;
  publishWorld(out.tick);
  publishReport(kEnvironment, out.tick, glocal_msgs::TickReport::UPDATE, told);
}

}  // namespace glocal_environment
