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

#include "glocal_ros/service_call.h"

namespace glocal_agent {

LockAnswer AgentNode::lockTask(int task) {
  glocal_msgs::LockTask call;
  call.request.agent = params_.agent;
  call.request.task = mission_.tasks[task].name;
  call.request.acquire = true;
  if (!lock_task_.call(call)) {
    ROS_ERROR("%s: lock_task call failed for %s", params_.agent.c_str(), call.request.task.c_str());
    return LockAnswer::Error;
  }
  return call.response.granted ? LockAnswer::Granted : LockAnswer::Held;
}

LockAnswer AgentNode::lockPlanner() {
  glocal_msgs::LockPlanner call;
  call.request.agent = params_.agent;
  call.request.acquire = true;
  if (!lock_planner_.call(call)) {
    ROS_ERROR("%s: lock_planner call failed", params_.agent.c_str());
    return LockAnswer::Error;
  }
  return call.response.granted ? LockAnswer::Granted : LockAnswer::Held;
}

void AgentNode::publishHelpRequest(int task, std::uint64_t request_id, std::uint32_t tick) {
  help_pub_.publish(helpRequestMsg(mission_, params_.agent, task, request_id, tick));
}

bool AgentNode::assignTask(const std::string& winner, int task, std::uint64_t request_id, std::uint32_t tick) {
  glocal_msgs::AssignTask assign;
  assign.request.negotiator = params_.agent;
  assign.request.task = mission_.tasks[task].name;
  assign.request.request_id = request_id;
  assign.request.tick = tick;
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
  glocal_msgs::RequestReplan replan;
  replan.request.requester = params_.agent;
  replan.request.tick = tick;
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
  glocal_msgs::LockPlanner call;
  call.request.agent = params_.agent;
  call.request.acquire = false;
  if (glocal_ros::callWithTimeout(nh_, "lock_planner", call, 5.0) != glocal_ros::CallResult::Ok) {
    ROS_ERROR("%s: could not release the planner lock", params_.agent.c_str());
  }
}

void AgentNode::logSummary(const NegotiationJob& job, const NegotiationSummary& summary) {
  const std::string whose = job.failed_agent < 0 ? "the allocation round" : mission_.agents[job.failed_agent].name;
  if (!summary.timed_out.empty()) {
    ROS_WARN("%s: t_w = %.1f s passed before every reply came, for %zu task(s) of %s", params_.agent.c_str(),
             params_.run.reply_timeout_s, summary.timed_out.size(), whose.c_str());
  }
  if (!summary.failed.empty()) {
    ROS_INFO("%s: %zu of the tasks of %s found no helper%s", params_.agent.c_str(), summary.failed.size(),
             whose.c_str(), summary.replan_requested ? "; re-plan requested" : "");
  }
  if (summary.planner_by_strategy) {
    ROS_INFO("%s: %s sent to the planner by replan_strategy %s", params_.agent.c_str(), whose.c_str(),
             glocal::name(params_.run.replan_strategy));
  }
}

// On the worker thread: one negotiation, the tick's report, and the follow-up of a re-plan.
void AgentNode::runNegotiation(const NegotiationJob& job) {
  const NegotiationSummary summary = negotiator_->run(job);
  logSummary(job, summary);
  report(job.tick, false);
  // After the report, so the clock can run up to the tick the plan is due at (the planner
  // plans from the state after the request): see the re-plan through a planner crash.
  if (!summary.replan_requested) return;
  const glocal::ReplanFollowUp follow =
      glocal::followReplan(static_cast<glocal::ReplanPort&>(*this), job.tick, summary.replan_accepted,
                           glocal::ReplanRetryPolicy::of(params_.run));
  if (follow.requests > 0 && follow.served) {
    ROS_WARN("%s: re-plan of tick %u served after %d more request(s)", params_.agent.c_str(), job.tick,
             follow.requests);
  }
  if (!follow.served && !negotiator_->replies().stopped()) {
    ROS_ERROR("%s: re-plan of tick %u not served after %d more request(s); releasing the planner lock",
              params_.agent.c_str(), job.tick, follow.requests);
    releasePlanner();
  }
}

}  // namespace glocal_agent
