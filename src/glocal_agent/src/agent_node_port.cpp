// The agent node as the Negotiator's NegotiationPort: locks, assignments and re-plan requests
// are service calls, help requests and allocations are messages (called on the worker thread).
#include <glocal_msgs/AssignTask.h>
#include <glocal_msgs/HelpRequest.h>
#include <glocal_msgs/LockPlanner.h>
#include <glocal_msgs/LockTask.h>
#include <glocal_msgs/RequestReplan.h>
#include <glocal_msgs/TaskAllocation.h>

#include "glocal_agent/agent_node.h"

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

std::size_t AgentNode::expectedReplies() {
  std::lock_guard<std::mutex> lock(core_mutex_);
  return core_->othersAlive();
}

Reply AgentNode::ownReply(int task) {
  std::lock_guard<std::mutex> lock(core_mutex_);
  return core_->replyTo(task);
}

void AgentNode::publishHelpRequest(int task, std::uint64_t request_id, std::uint32_t tick) {
  const glocal::Task& t = mission_.tasks[task];
  glocal_msgs::HelpRequest request;
  request.request_id = request_id;
  request.requester = params_.agent;
  request.task = t.name;
  request.capability = mission_.capabilities[t.capability];
  request.x = t.position.x;
  request.y = t.position.y;
  request.duration_s = t.duration_s;
  request.tick = tick;
  help_pub_.publish(request);
}

bool AgentNode::assignTask(const std::string& winner, int task, std::uint64_t request_id, std::uint32_t tick) {
  glocal_msgs::AssignTask assign;
  assign.request.negotiator = params_.agent;
  assign.request.task = mission_.tasks[task].name;
  assign.request.request_id = request_id;
  assign.request.tick = tick;
  const int w = mission_.agentIndex(winner);
  const bool accepted = w >= 0 && assign_clients_.at(w).call(assign) && assign.response.accepted;
  if (!accepted) ROS_WARN("%s: %s did not accept %s", params_.agent.c_str(), winner.c_str(), assign.request.task.c_str());
  return accepted;
}

void AgentNode::awardSelf(int task) {
  std::lock_guard<std::mutex> lock(core_mutex_);
  core_->award(task);
}

void AgentNode::publishAllocation(int task, std::uint64_t request_id, std::uint32_t tick,
                                  const std::optional<Reply>& winner) {
  glocal_msgs::TaskAllocation allocation;
  allocation.request_id = request_id;
  allocation.negotiator = params_.agent;
  allocation.task = mission_.tasks[task].name;
  allocation.tick = tick;
  if (winner) {
    allocation.winner = winner->agent;
    allocation.value = winner->value();
  }
  allocation_pub_.publish(allocation);
}

bool AgentNode::requestReplan(std::uint32_t tick) {
  glocal_msgs::RequestReplan replan;
  replan.request.requester = params_.agent;
  replan.request.tick = tick;
  if (!request_replan_.call(replan) || !replan.response.accepted) {
    ROS_ERROR("%s: re-plan request at tick %u refused: %s", params_.agent.c_str(), tick,
              replan.response.message.c_str());
    return false;
  }
  return true;
}

void AgentNode::negotiationStarted() {
  std::lock_guard<std::mutex> lock(core_mutex_);
  core_->stateMachine().negotiationStarted();
}

void AgentNode::negotiationEnded() {
  std::lock_guard<std::mutex> lock(core_mutex_);
  core_->stateMachine().negotiationEnded();
}

}  // namespace glocal_agent
