// The environment node's handling of real faults (docs/faults.md, docs/design.md §10):
// heartbeats and liveness links watched on the watchdog's thread, an agent that stopped taking
// part declared failed (referee, clock), and the follow-up of a re-plan whose requester died.
#include <glocal_msgs/RequestReplan.h>
#include <glocal_msgs/TickReport.h>

#include <chrono>
#include <cstdio>

#include "glocal_environment/environment_node.h"
#include "glocal_ros/service_call.h"

namespace glocal_environment {

void EnvironmentNode::onHeartbeat(const glocal_msgs::Heartbeat& beat) {
  const int a = mission_.agentIndex(beat.agent);
  if (a < 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  last_heartbeat_[a] = ros::WallTime::now();
}

// Watchdog thread, every 0.1 s: keep every liveness link busy (a write to a dead peer is what
// drops the link), then look for agents whose link dropped or who went silent.
void EnvironmentNode::checkLiveness(const ros::WallTimerEvent&) {
  if (finished_) return;
  glocal_msgs::Heartbeat ping;
  ping.agent = kEnvironment;
  struct Failed {
    int agent;
    FailureCause cause;
    std::string why;
  };
  std::vector<Failed> failed;
  const ros::WallTime now = ros::WallTime::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t a = 0; a < mission_.agents.size(); ++a) {
      if (referee_->world().broken(static_cast<int>(a))) continue;
      liveness_pub_[a].publish(ping);
      const bool linked = liveness_pub_[a].getNumSubscribers() > 0;
      const bool was_linked = linked_[a];
      linked_[a] = was_linked || linked;
      if (!ready_) continue;  // before the start nobody is judged: the launch is still coming up
      const double silent = (now - last_heartbeat_[a]).toSec();
      if (was_linked && !linked) {
        failed.push_back({static_cast<int>(a), FailureCause::Crash, "its connection dropped"});
      } else if (silent > params_.agent_timeout_s) {
        char text[96];
        std::snprintf(text, sizeof text, "no heartbeat for %.1f s", silent);
        failed.push_back({static_cast<int>(a), FailureCause::Hang, text});
      }
    }
  }
  for (const Failed& f : failed) declareFailed(f.agent, f.cause, f.why);
}

void EnvironmentNode::declareFailed(int agent, FailureCause cause, const std::string& why) {
  std::optional<std::uint32_t> orphaned;
  std::uint32_t tick = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!referee_->agentLeft(agent, cause)) return;
    tick = referee_->collectingTick();
    if (!ticking_) {
      gone_before_start_.push_back(mission_.agents[agent].name);
      glocal_msgs::Departures departures;
      departures.agents = gone_before_start_;
      departures_pub_.publish(departures);
    }
    orphaned = referee_->takeOrphanedReplan();
  }
  const std::string& name = mission_.agents[agent].name;
  ROS_WARN("environment: %s failed (%s: %s) while tick %u was being collected", name.c_str(), glocal_environment::name(cause),
           why.c_str(), tick);
  // The clock must stop waiting for it too: it leaves the barrier, whatever tick it was in.
  publishReport(name, tick, glocal_msgs::TickReport::LEAVING);
  if (orphaned) {
    ROS_WARN("environment: %s held the planner lock for the re-plan of tick %u; following it up", name.c_str(), *orphaned);
    if (replan_follower_.joinable()) replan_follower_.join();  // at most one: the planner lock is one
    replan_follower_ = std::thread(&EnvironmentNode::followOrphanedReplan, this, *orphaned);
  }
  tryProcess();
}

namespace {
// The environment as the requester of a re-plan whose requester died (glocal_core/replan_retry.h).
class EnvironmentReplanPort : public glocal::ReplanPort {
 public:
  EnvironmentReplanPort(ros::NodeHandle nh, std::mutex& mutex, std::condition_variable& cv, const Referee& referee,
                        const std::atomic<bool>& finished, const int& planner_starts)
      : nh_(nh), mutex_(mutex), cv_(cv), referee_(referee), finished_(finished), planner_starts_(planner_starts) {}
  bool requestReplan(std::uint32_t tick) override {
    glocal_msgs::RequestReplan call;
    call.request.requester = kEnvironment;
    call.request.tick = tick;
    int starts = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      starts = planner_starts_;
    }
    const bool ok = glocal_ros::callWithTimeout(nh_, "request_replan", call, 10.0) == glocal_ros::CallResult::Ok &&
                    call.response.accepted;
    std::lock_guard<std::mutex> lock(mutex_);
    if (ok) starts_at_request_ = starts;
    return ok;
  }
  // Until the plan is in, the planner restarts (a respawned one knows nothing of the request),
  // or the timeout.
  bool awaitPlan(std::uint32_t tick, double timeout_s) override {
    (void)tick;
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                 [&] { return finished_ || !awaiting() || planner_starts_ != starts_at_request_; });
    return !finished_ && !awaiting();
  }
  bool pause(double seconds) override {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return finished_.load(); });
    return !finished_ && awaiting();
  }

 private:
  bool awaiting() const { return referee_.replanPending() && !referee_.planIn(); }
  ros::NodeHandle nh_;
  std::mutex& mutex_;
  std::condition_variable& cv_;
  const Referee& referee_;
  const std::atomic<bool>& finished_;
  const int& planner_starts_;  // guarded by mutex_
  int starts_at_request_ = 0;
};
}  // namespace

void EnvironmentNode::followOrphanedReplan(std::uint32_t tick) {
  EnvironmentReplanPort port(nh_, mutex_, plan_cv_, *referee_, finished_, planner_starts_);
  // Its requester may or may not have reached the planner before it died: ask (the planner
  // answers a request it already has without computing twice), then follow up.
  const bool requested = port.requestReplan(tick);
  const glocal::ReplanFollowUp follow = glocal::followReplan(port, tick, requested, replan_retry_);
  if (follow.served || finished_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!referee_->replanPending() || referee_->planIn()) return;
    referee_->abort("the re-plan of tick " + std::to_string(tick) + " was never served (planner unreachable)");
  }
  tryProcess();
}

}  // namespace glocal_environment
