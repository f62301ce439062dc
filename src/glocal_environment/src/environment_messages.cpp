#include "glocal_environment/environment_messages.h"

#include <stdexcept>

#include "glocal_ros/conversions.h"

namespace glocal_environment {

glocal_msgs::Departures departuresMsg(const std::vector<std::string>& agents) {
  glocal_msgs::Departures msg;
  msg.agents = agents;
  return msg;
}

AgentReport reportFromMsg(const glocal::Mission& mission, const glocal_msgs::AgentState& msg) {
  AgentReport r;
  r.agent = mission.agentIndex(msg.agent);
  if (r.agent < 0) throw std::invalid_argument("state from unknown agent '" + msg.agent + "'");
  r.tick = msg.tick;
  r.position = {msg.x, msg.y};
  r.mode = msg.state;
  r.allocated = glocal_ros::taskIndices(mission, msg.allocated_tasks, "agent_state " + msg.agent);
  r.completed_now = glocal_ros::taskIndices(mission, msg.completed_now, "agent_state " + msg.agent);
  r.current_task = msg.current_task.empty() ? -1 : mission.taskIndex(msg.current_task);
  if (!msg.current_task.empty() && r.current_task < 0) {
    throw std::invalid_argument("agent_state " + msg.agent + ": unknown current_task '" + msg.current_task + "'");
  }
  r.work_done_s = msg.work_done_s;
  return r;
}

glocal_msgs::WorldState worldToMsg(const glocal::Mission& mission, const WorldSnapshot& world) {
  glocal_msgs::WorldState w;
  w.tick = world.tick;
  for (std::size_t a = 0; a < mission.agents.size(); ++a) {
    const WorldSnapshot::Agent& agent = world.agents[a];
    glocal_msgs::AgentState s;
    s.agent = mission.agents[a].name;
    s.tick = world.tick;
    if (const auto& r = agent.latest) {
      s.x = r->position.x;
      s.y = r->position.y;
      s.state = r->mode;
      s.current_task = r->current_task >= 0 ? mission.tasks[r->current_task].name : "";
      s.work_done_s = r->work_done_s;
      s.allocated_tasks = glocal_ros::taskNames(mission, r->allocated);
      s.completed_now = glocal_ros::taskNames(mission, r->completed_now);
    }
    s.lost_capabilities = mission.capabilityNames(agent.lost);
    if (agent.broken) {
      s.state = glocal_msgs::AgentState::BROKEN;
      w.broken_agents.push_back(s.agent);
    }
    w.agents.push_back(s);
  }
  for (std::size_t task = 0; task < mission.tasks.size(); ++task) {
    if (world.completed[task]) w.completed_tasks.push_back(mission.tasks[task].name);
  }
  w.replan_pending = world.replan_pending;
  w.replan_requested_tick = world.replan_requested_tick;
  return w;
}

glocal_msgs::MissionResult resultToMsg(const glocal::Mission& mission, const WorldBook& world,
                                       const MissionResult& result) {
  glocal_msgs::MissionResult m;
  m.mission = mission.name;
  m.approach = result.approach;
  m.seed = result.seed;
  m.makespan_ticks = result.makespan_ticks;
  m.tick_s = result.tick_s;
  for (const auto& f : result.failures) {
    glocal_msgs::FailureRecord r;
    r.agent = mission.agents[f.agent].name;
    r.tick = f.tick;
    r.repaired_by = f.repaired_by.empty() ? "none" : f.repaired_by;
    r.cause = name(f.cause);
    r.kind = name(f.kind);
    r.capability = f.kind == FailureExtent::Partial ? mission.capabilities[f.capability] : "";
    m.failures.push_back(r);
  }
  m.replans_planner = result.replans_planner;
  m.replans_agents = result.replans_agents;
  m.tasks_total = mission.tasks.size();
  m.tasks_completed = world.completedCount();
  m.executions = world.executions();
  for (std::size_t t = 0; t < mission.tasks.size(); ++t) {
    const auto& c = world.completions()[t];
    if (!c) continue;
    glocal_msgs::TaskCompletion tc;
    tc.task = mission.tasks[t].name;
    tc.agent = mission.agents[c->agent].name;
    tc.tick = c->tick;
    m.completions.push_back(tc);
  }
  m.wall_time_s = result.wall_time_s;
  m.aborted = result.aborted;
  return m;
}

namespace {
std::string victimName(const glocal::Mission& mission, const TickOutcome& out) {
  return out.failed_agent && !out.allocation_round ? mission.agents[*out.failed_agent].name : "";
}
}  // namespace

glocal_msgs::FailureNotice failureNotice(const glocal::Mission& mission, const TickOutcome& out) {
  glocal_msgs::FailureNotice notice;
  notice.agent = victimName(mission, out);
  notice.tick = out.tick;
  notice.cause = name(out.cause);
  notice.kind = name(out.kind);
  notice.capability = out.kind == FailureExtent::Partial ? mission.capabilities[out.capability] : "";
  return notice;
}

glocal_msgs::NotifyFailure::Request noticeRequest(const glocal::Mission& mission, const TickOutcome& out) {
  glocal_msgs::NotifyFailure::Request r;
  r.failed_agent = victimName(mission, out);
  r.tick = out.tick;
  r.cause = name(out.cause);
  // kind "allocation" (approach agents): a round over the named tasks, nobody failed.
  r.kind = out.allocation_round ? "allocation" : name(out.kind);
  if (out.kind == FailureExtent::Partial) r.capability = mission.capabilities[out.capability];
  if (out.namesTasks()) r.tasks = glocal_ros::taskNames(mission, out.repair_tasks);
  return r;
}

std::vector<std::string> notifyServices(const glocal::Mission& mission, const std::vector<bool>& out) {
  std::vector<std::string> services;
  for (std::size_t a = 0; a < mission.agents.size(); ++a) {
    if (a >= out.size() || !out[a]) services.push_back(mission.agents[a].name + "/notify_failure");
  }
  return services;
}

}  // namespace glocal_environment
