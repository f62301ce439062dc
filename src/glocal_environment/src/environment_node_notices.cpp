// The environment node's announcements (docs/design.md §2, step 4): on the notifier thread, each
// closed tick's failure or allocation round is told to every agent, one by one, then the tick's
// world state is published.
#include <glocal_msgs/FailureNotice.h>
#include <glocal_msgs/NotifyFailure.h>
#include <glocal_msgs/TickReport.h>

#include "glocal_environment/environment_node.h"
#include "glocal_ros/conversions.h"
#include "glocal_ros/service_call.h"

namespace glocal_environment {

// Nobody reports the next tick before its world state is out, so the notifier is always done
// with tick t before tick t + 1 can close: announcements never overlap.
void EnvironmentNode::notifierLoop() {
  for (;;) {
    TickOutcome out;
    {
      std::unique_lock<std::mutex> lock(notify_mutex_);
      notify_cv_.wait(lock, [&] { return stop_notifier_ || !to_announce_.empty(); });
      if (stop_notifier_) return;
      out = std::move(to_announce_.front());
      to_announce_.pop_front();
    }
    announce(out);
  }
}

// The report closes the tick for the clock; it names the agents told of this tick's notice, which
// negotiate once the world state is in and hold the clock until they report (TickBarrier).
void EnvironmentNode::announce(const TickOutcome& out) {
  std::vector<std::string> told;
  if (out.failed_agent || out.allocation_round) told = notifyFailure(out);  // may wait on a hung agent: no lock held
  if (finished_) return;
  publishWorld(out.tick);
  publishReport(kEnvironment, out.tick, glocal_msgs::TickReport::UPDATE, told);
}

std::vector<std::string> EnvironmentNode::notifyFailure(const TickOutcome& out) {
  const int victim = out.failed_agent ? *out.failed_agent : -1;  // -1: an allocation round
  const std::uint32_t t = out.tick;
  const std::string name = victim >= 0 ? mission_.agents[victim].name : "";
  const bool real = out.cause != FailureCause::Injected;
  const bool partial = out.kind == FailureExtent::Partial;
  // One by one (paper section VI.A), the victim first — unless it is really gone: a dead or hung
  // process is not asked anything. A partial victim is live: it comes first, and once only.
  std::vector<int> order;
  if (!real && victim >= 0) order.push_back(victim);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int a : referee_->world().liveAgents()) {
      if (a != victim || real) order.push_back(a);
    }
  }
  if (out.allocation_round) {
    ROS_INFO("environment: allocation round at tick %u, %zu task(s) to place", t, out.repair_tasks.size());
    return notifyEach(order, out, "", "allocation");
  }
  if (partial) {
    ROS_WARN("environment: %s loses capability '%s' at tick %u (%d of %d), %zu task(s) to repair", name.c_str(),
             mission_.capabilities[out.capability].c_str(), t, referee_->failuresInjected(), referee_->failuresPlanned(),
             out.repair_tasks.size());
  } else if (real) {
    ROS_WARN("environment: %s's failure (%s) announced at tick %u, %zu task(s) to repair", name.c_str(),
             glocal_environment::name(out.cause), t, out.repair_tasks.size());
  } else {
    ROS_WARN("environment: %s fails at tick %u (%d of %d)", name.c_str(), t, referee_->failuresInjected(),
             referee_->failuresPlanned());
  }
  glocal_msgs::FailureNotice notice;
  notice.agent = name;
  notice.tick = t;
  notice.cause = glocal_environment::name(out.cause);
  notice.kind = glocal_environment::name(out.kind);
  notice.capability = partial ? mission_.capabilities[out.capability] : "";
  failure_pub_.publish(notice);
  return notifyEach(order, out, name, notice.kind);
}

// Returns the agents the notice may have reached: only they know of it, so only they will report.
std::vector<std::string> EnvironmentNode::notifyEach(const std::vector<int>& order, const TickOutcome& out,
                                                     const std::string& name, const std::string& kind) {
  std::vector<std::string> told;
  glocal_msgs::NotifyFailure notice;  // the same request for everybody
  notice.request.failed_agent = name;
  notice.request.tick = out.tick;
  notice.request.cause = glocal_environment::name(out.cause);
  notice.request.kind = kind;
  if (out.kind == FailureExtent::Partial) notice.request.capability = mission_.capabilities[out.capability];
  if (out.namesTasks()) notice.request.tasks = glocal_ros::taskNames(mission_, out.repair_tasks);
  for (int a : order) {
    if (finished_) return told;  // the watchdog ended the run
    glocal_msgs::NotifyFailure call = notice;
    // Bounded: an agent that hangs meanwhile is found by the liveness check, not waited for.
    const auto r = glocal_ros::callWithTimeout(nh_, mission_.agents[a].name + "/notify_failure", call, params_.agent_timeout_s);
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
