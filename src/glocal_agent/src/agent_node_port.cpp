// The agent node as the Negotiator's NegotiationPort: locks, assignments and re-plan requests
// are service calls, help requests and allocations are messages (called on the worker thread);
// and the worker thread itself.
#include <glocal_msgs/AssignTask.h>
#include <glocal_msgs/HelpRequest.h>
#include <glocal_msgs/LockPlanner.h>
#include <glocal_msgs/LockTask.h>
#include <glocal_msgs/RequestReplan.h>
#include <glocal_msgs/TaskAllocation.h>
#include <glocal_msgs/TickReport.h>

#include <chrono>

#include "glocal_agent/agent_messages.h"
#include "glocal_agent/agent_node.h"
#include "glocal_agent/negotiation_log.h"

#include "glocal_ros/conversions.h"
#include "glocal_ros/service_call.h"

namespace glocal_agent {

namespace {
// How long a lock call waits for a respawned environment [wall s]: it is back within about a
// second (docs/faults.md); one that is not back in this time is not coming back.
constexpr double kEnvironmentRespawnWaitS = 30.0;

// A lock asked of the environment (a persistent client, made again through a respawn of the
// environment): Error when the call itself failed.
template <class Call>
LockAnswer lockAnswer(ros::NodeHandle& nh, ros::ServiceClient& client, const char* service, Call& call,
                      const std::string& what, double wait_s) {
  if (!glocal_ros::callReconnecting(nh, client, service, call, wait_s)) {
    ROS_ERROR("%s call failed", what.c_str());
    return LockAnswer::Error;
  }
  return call.response.granted ? LockAnswer::Granted : LockAnswer::Held;
}
}  // namespace

LockAnswer AgentNode::lockTask(int task) {
  glocal_msgs::LockTask call = lockTaskCall(mission_, params_.agent, task);
  return lockAnswer(nh_, lock_task_, "lock_task", call, params_.agent + ": lock_task of " + call.request.task,
                    kEnvironmentRespawnWaitS);
}

LockAnswer AgentNode::lockPlanner() {
  glocal_msgs::LockPlanner call = lockPlannerCall(params_.agent, true);
  return lockAnswer(nh_, lock_planner_, "lock_planner", call, params_.agent + ": lock_planner",
                    kEnvironmentRespawnWaitS);
}

void AgentNode::publishHelpRequest(int task, std::uint64_t request_id, std::uint32_t tick) {
  help_pub_.publish(helpRequestMsg(mission_, params_.agent, task, request_id, tick));
}

bool AgentNode::assignTask(const std::string& winner, int task, std::uint64_t request_id, std::uint32_t tick) {
  glocal_msgs::AssignTask assign = assignCall(mission_, params_.agent, task, request_id, tick);
  // Bounded by t_w: a winner that hung after replying must not hang this negotiation (and so
  // the clock); it counts as a refusal, and the task goes to the planner.
  const int w = mission_.agentIndex(winner);
  const bool accepted = w >= 0 &&
                        glocal_ros::callWithTimeout(nh_, winner + "/assign_task", assign,
                                                    params_.run.reply_timeout_s) == glocal_ros::CallResult::Ok &&
                        assign.response.accepted;
  if (!accepted) ROS_WARN("%s: %s did not accept %s", params_.agent.c_str(), winner.c_str(), assign.request.task.c_str());
  return accepted;
}

void AgentNode::publishAllocation(int task, std::uint64_t request_id, std::uint32_t tick,
                                  const std::optional<Reply>& winner) {
  allocation_pub_.publish(allocationMsg(mission_, params_.agent, task, request_id, tick, winner));
}

bool AgentNode::requestReplan(std::uint32_t tick) {
  glocal_msgs::RequestReplan replan = glocal_ros::replanCall(params_.agent, tick);
  // A fresh connection each time: the planner may have died and respawned since the last call.
  const int starts = plan_watch_.plannerStarts();
  const glocal_ros::CallResult r =
      glocal_ros::callWithTimeout(nh_, "request_replan", replan, params_.run.reply_timeout_s);
  if (r != glocal_ros::CallResult::Ok || !replan.response.accepted) {
    ROS_ERROR("%s: re-plan request at tick %u %s%s", params_.agent.c_str(), tick,
              r == glocal_ros::CallResult::Ok ? "refused: " : "failed: planner unreachable",
              replan.response.message.c_str());
    return false;
  }
  plan_watch_.requestAccepted(starts);
  return true;
}

bool AgentNode::awaitPlan(std::uint32_t tick, double timeout_s) {
  const std::string service = nh_.resolveName("request_replan");
  // Twice a second without news, check that the planner is still there: a dead one is asked again at once.
  const PlanWatch::Outcome outcome =
      plan_watch_.await(tick, timeout_s, 0.5, [&service] { return ros::service::exists(service, false); });
  if (outcome == PlanWatch::Outcome::PlannerRestarted || outcome == PlanWatch::Outcome::PlannerGone) {
    ROS_WARN("%s: %s while re-plan %u was pending", params_.agent.c_str(), name(outcome), tick);
  }
  return outcome == PlanWatch::Outcome::Served;
}

void AgentNode::releasePlanner() {
  glocal_msgs::LockPlanner call = lockPlannerCall(params_.agent, false);
  if (glocal_ros::callWithTimeout(nh_, "lock_planner", call, 5.0) != glocal_ros::CallResult::Ok) {
    ROS_ERROR("%s: could not release the planner lock", params_.agent.c_str());
  }
}

void AgentNode::log(const std::vector<LogLine>& lines) {
  for (const LogLine& line : lines) {
    if (line.level == LogLevel::Info) ROS_INFO("%s", line.text.c_str());
    if (line.level == LogLevel::Warn) ROS_WARN("%s", line.text.c_str());
    if (line.level == LogLevel::Error) ROS_ERROR("%s", line.text.c_str());
  }
}

// On the worker thread: one negotiation, the tick's report, and the follow-up of a re-plan.
void AgentNode::runNegotiation(const NegotiationJob& job) {
  const NegotiationSummary summary = negotiator_->run(job);
  log(negotiationLines(mission_, params_.agent, job, summary, params_.run));
  report(job.tick, false);
  // After the report, so the clock can run up to the tick the plan is due at (the planner
  // plans from the state after the request): see the re-plan through a planner crash.
  if (!summary.replan_requested) return;
  const glocal::ReplanFollowUp follow =
      glocal::followReplan(static_cast<glocal::ReplanPort&>(*this), job.tick, summary.replan_accepted,
                           glocal::ReplanRetryPolicy::of(params_.run));
  const bool stopped = negotiator_->replies().stopped();
  log(followUpLines(params_.agent, job.tick, follow, stopped));
  if (!follow.served && !stopped) releasePlanner();
}

}  // namespace glocal_agent
