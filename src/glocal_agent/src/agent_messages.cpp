#include "glocal_agent/agent_messages.h"

#include <limits>
#include <stdexcept>

#include "glocal_ros/conversions.h"
#include "glocal_ros/senders.h"
#include "glocal_ros/world_update_messages.h"

namespace glocal_agent {

namespace {

WorldView emptyWorld(const glocal::Mission& mission) {
  WorldView world;
  world.completed.assign(mission.tasks.size(), false);
  world.allocated.assign(mission.agents.size(), {});
  world.broken.assign(mission.agents.size(), false);
  world.positions.assign(mission.agents.size(), glocal::Vec2{});
  world.lost.assign(mission.agents.size(), 0);
  return world;
}

// Agent `a`'s entry in a world state (or a world update), its names as indices.
DecodedUpdate::Entry decodeEntry(const glocal::Mission& mission, int a, const glocal_msgs::AgentState& s,
                                 const char* context) {
  DecodedUpdate::Entry e;
  e.agent = a;
  e.allocated = glocal_ros::taskIndices(mission, s.allocated_tasks, context);
  e.broken = s.state == glocal_msgs::AgentState::BROKEN;
  e.position = glocal::Vec2{s.x, s.y};
  for (const auto& c : s.lost_capabilities) {
    const int k = mission.capabilityIndex(c);
    if (k < 0) throw std::invalid_argument(std::string(context) + ": unknown capability '" + c + "' of " + s.agent);
    e.lost |= glocal::CapabilityMask{1} << k;
  }
  return e;
}

void takeEntry(WorldView& world, const DecodedUpdate::Entry& e) {
  world.allocated[e.agent] = e.allocated;
  world.broken[e.agent] = e.broken;
  world.positions[e.agent] = e.position;
  world.lost[e.agent] = e.lost;
}

}  // namespace

WorldView worldFromMsg(const glocal::Mission& mission, const glocal_msgs::WorldState& msg) {
  WorldView world = emptyWorld(mission);
  world.tick = msg.tick;
  world.replan_pending = msg.replan_pending;
  world.replan_requested_tick = msg.replan_requested_tick;
  for (int t : glocal_ros::taskIndices(mission, msg.completed_tasks, "world_state")) world.completed[t] = true;
  for (const auto& s : msg.agents) {
    const int a = mission.agentIndex(s.agent);
    if (a < 0) continue;
    takeEntry(world, decodeEntry(mission, a, s, "world_state"));
  }
  return world;
}

DecodedUpdate decodeWorldUpdate(const glocal::Mission& mission, const glocal_msgs::WorldUpdate& u) {
  glocal_ros::checkProgressed(u, mission.agents.size());
  DecodedUpdate d;
  d.tick = u.tick;
  d.keyframe = u.keyframe;
  d.replan_pending = u.replan_pending;
  d.replan_requested_tick = u.replan_requested_tick;
  d.progressed.reserve(u.progressed.size());
  for (std::size_t i = 0; i < u.progressed.size(); ++i) {
    d.progressed.emplace_back(u.progressed[i], glocal::Vec2{u.progressed_x[i], u.progressed_y[i]});
  }
  for (const auto& s : u.changed) {
    const int a = mission.agentIndex(s.agent);
    if (a < 0) continue;  // as in a world state: agents not in the mission are skipped
    d.changed.push_back(decodeEntry(mission, a, s, "world_update"));
  }
  d.completed = glocal_ros::taskIndices(mission, u.completed_tasks, "world_update");
  return d;
}

void applyDecodedUpdate(const glocal::Mission& mission, WorldView& world, const DecodedUpdate& d) {
  if (d.keyframe) world = emptyWorld(mission);
  if (world.positions.size() != mission.agents.size() || world.completed.size() != mission.tasks.size()) {
    throw std::invalid_argument("world_update: a delta on a world of another mission");
  }
  world.tick = d.tick;
  world.replan_pending = d.replan_pending;
  world.replan_requested_tick = d.replan_requested_tick;
  for (const auto& [a, position] : d.progressed) world.positions[a] = position;
  for (const auto& e : d.changed) takeEntry(world, e);
  for (int t : d.completed) world.completed[t] = true;
}

void applyWorldUpdate(const glocal::Mission& mission, WorldView& world, const glocal_msgs::WorldUpdate& u) {
  applyDecodedUpdate(mission, world, decodeWorldUpdate(mission, u));
}

PlanView planFromMsg(const glocal::Mission& mission, int self, const glocal_msgs::Plan& msg) {
  PlanView plan;
  plan.plan_id = msg.plan_id;
  plan.requested_tick = msg.requested_tick;
  plan.effective_tick = msg.effective_tick;
  plan.tasks = glocal_ros::assignmentsFromMsg(mission, msg).at(self);
  return plan;
}

glocal_msgs::AgentState stateToMsg(const glocal::Mission& mission, const std::string& agent, const StateReport& r) {
  glocal_msgs::AgentState s;
  s.agent = agent;
  s.tick = r.tick;
  s.x = r.position.x;
  s.y = r.position.y;
  s.state = static_cast<std::uint8_t>(r.mode);
  s.current_task = r.current_task >= 0 ? mission.tasks[r.current_task].name : "";
  s.work_done_s = r.work_done_s;
  s.allocated_tasks = glocal_ros::taskNames(mission, r.allocated);
  s.completed_now = glocal_ros::taskNames(mission, r.completed_now);
  return s;
}

std::optional<Notice> noticeFromRequest(const glocal::Mission& mission, const glocal_msgs::NotifyFailure::Request& req,
                                        std::string& error) {
  const bool allocation = req.kind == "allocation";
  const bool partial = req.kind == "partial";
  Notice n;
  n.tick = req.tick;
  n.failed_agent = allocation ? -1 : mission.agentIndex(req.failed_agent);
  n.lost_capability = partial ? mission.capabilityIndex(req.capability) : -1;
  n.real = req.cause == "crash" || req.cause == "hang" || req.cause == "navigation";
  n.blocked = req.kind == "blocked";
  if ((!allocation && n.failed_agent < 0) || (partial && n.lost_capability < 0)) {
    error = "notify_failure: unknown agent '" + req.failed_agent + "' or capability '" + req.capability + "'";
    return std::nullopt;
  }
  try {
    n.tasks = glocal_ros::taskIndices(mission, req.tasks, "notify_failure");
  } catch (const std::exception& e) {
    error = e.what();
    return std::nullopt;
  }
  return n;
}

std::optional<int> helpTask(const glocal::Mission& mission, const glocal_msgs::HelpRequest& request) {
  const int task = mission.taskIndex(request.task);
  if (task < 0 || mission.agentIndex(request.requester) < 0) return std::nullopt;
  return task;
}

glocal_msgs::LockTask lockTaskCall(const glocal::Mission& mission, const std::string& agent, int task) {
  glocal_msgs::LockTask call;
  call.request.agent = agent;
  call.request.task = mission.tasks[task].name;
  call.request.acquire = true;
  return call;
}

glocal_msgs::LockPlanner lockPlannerCall(const std::string& agent, bool acquire) {
  glocal_msgs::LockPlanner call;
  call.request.agent = agent;
  call.request.acquire = acquire;
  return call;
}

glocal_msgs::AssignTask assignCall(const glocal::Mission& mission, const std::string& negotiator, int task,
                                   std::uint64_t request_id, std::uint32_t tick) {
  glocal_msgs::AssignTask call;
  call.request.negotiator = negotiator;
  call.request.task = mission.tasks[task].name;
  call.request.request_id = request_id;
  call.request.tick = tick;
  return call;
}

glocal_msgs::WillingnessReply replyMsg(const glocal_msgs::HelpRequest& request, const std::string& responder,
                                       const Reply& reply) {
  glocal_msgs::WillingnessReply msg;
  msg.request_id = request.request_id;
  msg.requester = request.requester;
  msg.responder = responder;
  msg.task = request.task;
  msg.willingness = reply.willingness;
  msg.utility = reply.utility;
  msg.tick = request.tick;
  return msg;
}

std::optional<Reply> replyFromMsg(const glocal::Mission& mission, const std::string& requester,
                                  const glocal_msgs::WillingnessReply& msg) {
  const bool valid = mission.agentIndex(msg.responder) >= 0 && msg.responder != requester &&
                     glocal_ros::finiteIn(msg.willingness, -1.0, 1.0) &&
                     glocal_ros::finiteIn(msg.utility, 0.0, std::numeric_limits<double>::max());
  if (!valid) return std::nullopt;
  return Reply{msg.responder, msg.willingness, msg.utility};
}

glocal_msgs::HelpRequest helpRequestMsg(const glocal::Mission& mission, const std::string& requester, int task,
                                        std::uint64_t request_id, std::uint32_t tick) {
  const glocal::Task& t = mission.tasks[task];
  glocal_msgs::HelpRequest request;
  request.request_id = request_id;
  request.requester = requester;
  request.task = t.name;
  request.capability = mission.capabilities[t.capability];
  request.x = t.position.x;
  request.y = t.position.y;
  request.duration_s = t.duration_s;
  request.tick = tick;
  return request;
}

glocal_msgs::TaskAllocation allocationMsg(const glocal::Mission& mission, const std::string& negotiator, int task,
                                          std::uint64_t request_id, std::uint32_t tick,
                                          const std::optional<Reply>& winner) {
  glocal_msgs::TaskAllocation allocation;
  allocation.request_id = request_id;
  allocation.negotiator = negotiator;
  allocation.task = mission.tasks[task].name;
  allocation.tick = tick;
  if (winner) {
    allocation.winner = winner->agent;
    allocation.value = winner->value();
  }
  return allocation;
}

std::vector<std::string> readinessServices(const glocal::Mission& mission, const std::string& agent,
                                           const std::set<std::string>& gone, bool share_process) {
  std::vector<std::string> services = {"lock_task", "lock_planner", "request_replan"};
  if (share_process) return services;
  for (const auto& a : mission.agents)
    if (a.name != agent && !gone.count(a.name)) services.push_back(a.name + "/assign_task");
  return services;
}

}  // namespace glocal_agent
