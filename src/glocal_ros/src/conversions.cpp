#include "glocal_ros/conversions.h"

#include "glocal_core/mission_error.h"

namespace glocal_ros {

std::vector<std::string> taskNames(const glocal::Mission& mission, const std::vector<int>& tasks) {
  std::vector<std::string> names;
  names.reserve(tasks.size());
  for (int t : tasks) names.push_back(mission.tasks.at(t).name);
  return names;
}

std::vector<int> taskIndices(const glocal::Mission& mission, const std::vector<std::string>& names,
                             const std::string& context) {
  std::vector<int> out;
  out.reserve(names.size());
  for (const auto& name : names) {
    const int t = mission.taskIndex(name);
    if (t < 0) throw glocal::MissionError(context, "task", name, "unknown task in message");
    out.push_back(t);
  }
  return out;
}

glocal::MissionProgress progressFromWorld(const glocal::Mission& mission, const glocal_msgs::WorldState& world,
                                          bool keep_in_progress) {
  glocal::MissionProgress progress = glocal::startProgress(mission);
  for (const auto& t : taskIndices(mission, world.completed_tasks, "world_state.completed_tasks")) {
    progress.completed[t] = true;
  }
  for (const auto& s : world.agents) {
    const int a = mission.agentIndex(s.agent);
    if (a < 0) throw glocal::MissionError("world_state", "agents.agent", s.agent, "unknown agent in message");
    glocal::AgentProgress& p = progress.agents[a];
    p.position = {s.x, s.y};
    p.broken = s.state == glocal_msgs::AgentState::BROKEN;
    for (const auto& c : s.lost_capabilities) {
      const int k = mission.capabilityIndex(c);
      if (k < 0) throw glocal::MissionError("world_state", "agents.lost_capabilities", c, "unknown capability in message");
      p.lost |= glocal::CapabilityMask{1} << k;
    }
    if (keep_in_progress && !s.current_task.empty() && s.work_done_s > 0.0) {
      p.task_in_progress = taskIndices(mission, {s.current_task}, "world_state.current_task").front();
      p.work_done_s = s.work_done_s;
    }
  }
  for (const auto& name : world.broken_agents) {
    const int a = mission.agentIndex(name);
    if (a < 0) throw glocal::MissionError("world_state", "broken_agents", name, "unknown agent in message");
    progress.agents[a].broken = true;
  }
  return progress;
}

glocal_msgs::Plan planToMsg(const glocal::Mission& mission, const glocal::Plan& plan) {
  glocal_msgs::Plan msg;
  msg.mission = mission.name;
  msg.makespan_s = plan.makespan_s;
  msg.planning_wall_time_s = plan.planner.wall_time_s;
  for (std::size_t a = 0; a < mission.agents.size(); ++a) {
    glocal_msgs::Assignment assignment;
    assignment.agent = mission.agents[a].name;
    assignment.tasks = taskNames(mission, plan.assignments.at(a));
    msg.assignments.push_back(assignment);
  }
  return msg;
}

std::vector<std::vector<int>> assignmentsFromMsg(const glocal::Mission& mission, const glocal_msgs::Plan& plan) {
  std::vector<std::vector<int>> out(mission.agents.size());
  for (const auto& assignment : plan.assignments) {
    const int a = mission.agentIndex(assignment.agent);
    if (a < 0) throw glocal::MissionError("plan", "assignments.agent", assignment.agent, "unknown agent in message");
    out[a] = taskIndices(mission, assignment.tasks, "plan.assignments");
  }
  return out;
}

glocal_msgs::TickReport tickReport(const std::string& reporter, std::uint32_t tick, std::uint8_t kind,
                                   const std::vector<std::string>& awaited) {
  glocal_msgs::TickReport r;
  r.reporter = reporter;
  r.tick = tick;
  r.kind = kind;
  r.awaited = awaited;
  return r;
}

glocal_msgs::RequestReplan replanCall(const std::string& requester, std::uint32_t tick) {
  glocal_msgs::RequestReplan call;
  call.request.requester = requester;
  call.request.tick = tick;
  return call;
}

glocal_msgs::Heartbeat heartbeat(const std::string& sender, std::uint64_t seq) {
  glocal_msgs::Heartbeat beat;
  beat.agent = sender;
  beat.seq = seq;
  return beat;
}

}  // namespace glocal_ros
