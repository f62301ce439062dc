#include "glocal_agent/agent_core.h"

#include <algorithm>

namespace glocal_agent {

AgentCore::AgentCore(const glocal::Mission& mission, int self, double tick_s, ReplanTiming timing, double disposition,
                     NegotiationRules rules)
    : mission_(mission),
      groups_(glocal::missionGroups(mission)),
      self_(self),
      tick_s_(tick_s),
      timing_(timing),
      disposition_(disposition),
      rules_(rules),
      capabilities_(mission.agents.at(self).capabilities),
      executor_(mission, mission.agents.at(self).position, mission.speedOf(self)) {
  world_.completed.assign(mission.tasks.size(), false);
  world_.allocated.assign(mission.agents.size(), {});
  world_.broken.assign(mission.agents.size(), false);
  world_.positions.assign(mission.agents.size(), glocal::Vec2{});
  world_.lost.assign(mission.agents.size(), 0);
  blocked_.assign(mission.tasks.size(), false);
}

void AgentCore::observeWorld(const WorldView& world) {
  // Assigned into the held world, whose vectors keep their memory: a copy constructed per tick
  // made one allocation per agent's task list, a million per tick at 1000 agents in one process.
  world_ = world;
  // A capability the world state says this agent lost that it was never told of (its notice
  // failed): lose it now, as onFailure would have.
  if (self_ < static_cast<int>(world_.lost.size()) && (capabilities_ & world_.lost[self_])) {
    loseCapabilities(world_.lost[self_]);
  }
}

void AgentCore::loseCapabilities(glocal::CapabilityMask lost) {
  capabilities_ &= ~lost;
  // A task goes when this agent can no longer do it, or any task linked to it (the unit moves whole).
  auto cannot = [&](int task) {
    const glocal::CapabilityMask needs = glocal::unitNeeds(mission_, unitOf(task));
    return (capabilities_ & needs) != needs;
  };
  std::vector<bool> drop(mission_.tasks.size(), false);
  for (int task : executor_.route()) drop[task] = cannot(task);
  executor_.dropCompleted(drop);  // drops the marked tasks, as it does completed ones
  won_.erase(std::remove_if(won_.begin(), won_.end(), cannot), won_.end());
  refreshMode();
}

void AgentCore::offerPlan(PlanView plan) {
  if (plan.plan_id == 0 && initial_adopted_) return;
  if (plan.plan_id > 0 && static_cast<long long>(plan.requested_tick) <= adopted_request_tick_) return;
  plan_ = std::move(plan);
}

bool AgentCore::replanPendingForMe() const {
  return world_.replan_pending && static_cast<long long>(world_.replan_requested_tick) > adopted_request_tick_;
}

void AgentCore::refreshMode() { machine_.tasksChanged(!executor_.empty()); }

AgentCore::TickStatus AgentCore::tick(std::uint32_t t, const std::optional<NavigationSample>& nav) {
  completed_now_.clear();
  blocked_now_.clear();
  if (broken()) return TickStatus::Done;
  snapshot_active_ = false;  // a new tick ends the negotiation round

  const bool plan_due = plan_ && (plan_->effective_tick == 0 || t >= plan_->effective_tick);
  if (plan_due) {
    executor_.setRoute(plan_->tasks);
    if (plan_->plan_id == 0) initial_adopted_ = true;
    else adopted_request_tick_ = plan_->requested_tick;
    plan_.reset();
    won_.clear();
  } else if (!initial_adopted_) {
    return TickStatus::WaitForPlan;
  } else if (replanPendingForMe()) {
    // While the planner works every agent drops its tasks and idles (paper section VI.B).
    executor_.clear();
    won_.clear();
    if (timing_.mustWaitForPlan(t, world_.replan_requested_tick)) return TickStatus::WaitForPlan;
  }

  std::sort(won_.begin(), won_.end());
  // Each won unit: what is left of it, even if its head got done.
  for (int task : won_) executor_.take(unitOf(task), rules_.insertion);
  won_.clear();
  executor_.dropCompleted(world_.completed);
  // After its last task a robot drives to its depot, unless a re-plan is pending (it idles then).
  if (nav) {
    NavigatedStep step = executor_.advanceNavigated(tick_s_, *nav, !replanPendingForMe());
    completed_now_ = std::move(step.done);
    blocked_now_ = std::move(step.blocked);
    for (int task : blocked_now_) blocked_[task] = true;
    goal_ = step.goal;
  } else {
    completed_now_ = executor_.advance(tick_s_, !replanPendingForMe());
  }
  refreshMode();
  return TickStatus::Done;
}

std::vector<int> AgentCore::onFailure(int failed_agent, const std::vector<int>* tasks, int lost_capability,
                                      bool blocked) {
  if (failed_agent == self_ && lost_capability < 0 && !blocked) {
    machine_.broke();
    executor_.clear();
    won_.clear();
    return {};
  }
  // A partial failure of this agent: its route's tasks needing the capability are `tasks`.
  if (failed_agent == self_ && lost_capability >= 0) loseCapabilities(glocal::CapabilityMask{1} << lost_capability);
  std::vector<int> pending;
  for (int task : tasks ? *tasks : world_.allocated.at(failed_agent)) {
    if (!world_.completed[task]) pending.push_back(task);
  }
  pending = glocal::unitHeads(groups_, pending, world_.completed);
  snapshot_active_ = true;
  snapshot_position_ = executor_.position();
  snapshot_allocated_.clear();
  for (int task : executor_.route()) snapshot_allocated_.push_back(mission_.tasks[task].position);
  return pending;
}

Reply AgentCore::replyTo(int task) const {
  const glocal::Task& t = mission_.tasks.at(task);
  Reply reply;
  reply.agent = mission_.agents[self_].name;
  // The unit's capabilities: a missing one makes the agent unwilling, as a missing one of the task does.
  int needed = t.capability;
  for (int member : unitOf(task)) {
    if (!glocal::canDo(capabilities_, mission_.tasks[member].capability)) needed = mission_.tasks[member].capability;
  }
  reply.willingness = willingness(capabilities_, needed, disposition_);
  for (int member : unitOf(task)) {
    if (blocked_[member]) reply.willingness = -1.0;  // its navigation could not get there
  }
  if (snapshot_active_ && rules_.replies == glocal::ReplyState::Live) {
    // The snapshot plus what this agent has won so far in the round (joining its route next tick).
    std::vector<glocal::Vec2> allocated = snapshot_allocated_;
    for (int won : won_) {
      for (int member : unitOf(won)) allocated.push_back(mission_.tasks[member].position);
    }
    reply.utility = utility(snapshot_position_, allocated, t.position, mission_.travel());
  } else if (snapshot_active_) {
    reply.utility = utility(snapshot_position_, snapshot_allocated_, t.position, mission_.travel());
  } else {
    std::vector<glocal::Vec2> allocated;
    for (int k : executor_.route()) allocated.push_back(mission_.tasks[k].position);
    reply.utility = utility(executor_.position(), allocated, t.position, mission_.travel());
  }
  return reply;
}

std::size_t AgentCore::othersAlive() const {
  std::size_t alive = 0;
  for (std::size_t a = 0; a < world_.broken.size(); ++a) alive += !world_.broken[a] && static_cast<int>(a) != self_;
  return alive;
}

void AgentCore::award(int task) {
  if (!broken() && std::find(won_.begin(), won_.end(), task) == won_.end()) won_.push_back(task);
}

}  // namespace glocal_agent
