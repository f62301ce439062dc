#include "glocal_agent/agent_session.h"

#include <algorithm>
#include <stdexcept>

#include "glocal_agent/repair_forecast.h"

namespace glocal_agent {

AgentSession::AgentSession(const glocal::Mission& mission, int self, const glocal::RunConfig& run,
                           AgentSessionPort& port, bool keep_last_state,
                           std::shared_ptr<const PlannerLookahead> lookahead)
    : mission_(mission),
      self_(self),
      port_(port),
      keep_last_state_(keep_last_state),
      strategy_(makeRepairStrategy(run)),
      lookahead_(std::move(lookahead)),
      dispositions_(teamDispositions(mission, run)),
      core_(std::make_unique<AgentCore>(mission, self, run.tick_s, glocal::ReplanTiming::of(run),
                                        dispositions_.at(self), NegotiationRules::of(run))) {
  if (strategy_ && strategy_->needsLookahead() && !lookahead_) {
    throw std::invalid_argument("agent/replan_strategy lookahead: this agent was given no planner parameters");
  }
}

void AgentSession::plan(PlanView plan) {
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    latest_plan_id_ = std::max(latest_plan_id_, plan.plan_id);
    core_->offerPlan(std::move(plan));
  }
  if (waiting_tick_) {
    const std::uint32_t t = *waiting_tick_;
    waiting_tick_.reset();
    runTick(t);
  }
}

void AgentSession::tick(std::uint32_t t) {
  if (left_) return;
  // Each tick once: a clock that respawned sends the current one again.
  if (static_cast<long long>(t) <= last_tick_) return;
  last_tick_ = t;
  if (!tickRunnable(t, last_world_tick_)) {
    early_tick_ = t;
    return;
  }
  runTick(t);
}

void AgentSession::runTick(std::uint32_t t) {
  StateReport s;
  const std::optional<NavigationSample> nav = port_.navigation();
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    if (core_->broken()) return;
    if (core_->tick(t, nav) == AgentCore::TickStatus::WaitForPlan) {
      waiting_tick_ = t;  // resumed by plan()
      return;
    }
    const RouteExecutor& ex = core_->executor();
    s.tick = t;
    s.position = ex.position();
    s.mode = core_->stateMachine().mode();
    s.current_task = ex.currentTask();
    s.work_done_s = ex.workDone();
    s.allocated.assign(ex.route().begin(), ex.route().end());
    s.completed_now = core_->completedNow();
    s.blocked_now = core_->blockedNow();
    s.goal = core_->goal();
  }
  if (keep_last_state_) last_state_ = s;
  port_.publishState(s);
}

std::optional<StateReport> AgentSession::unconfirmedState() const {
  if (last_state_ && static_cast<long long>(last_state_->tick) > last_world_tick_ && !left_) return last_state_;
  return std::nullopt;
}

bool AgentSession::world(const WorldView& world) {
  // Under message loss the environment sends each world state again until the next tick.
  if (left_ || static_cast<long long>(world.tick) <= last_world_tick_) return false;
  const std::uint32_t t = world.tick;
  last_world_tick_ = t;
  bool broken;
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    // The environment declared this agent failed (it was hung and has resumed, or its link
    // dropped): it is out of the mission, whatever it thinks of itself.
    const bool declared = world.broken[self_];
    core_->observeWorld(world);
    if (declared && !core_->broken()) core_->onFailure(self_);
    broken = core_->broken();
  }
  if (broken) {
    left_ = true;
    port_.halt();
    port_.report(t, /*leaving=*/true);
    return true;
  }
  if (job_ && job_->tick == t) {
    // The report for this tick is sent when the negotiation is over: that is what holds the
    // clock during it.
    port_.negotiate(*job_);
    job_.reset();
  } else if (notified_tick_ == static_cast<long long>(t)) {
    port_.report(t, false);  // told, with nothing to negotiate
  }
  if (early_tick_ && tickRunnable(*early_tick_, last_world_tick_)) {
    const std::uint32_t next = *early_tick_;
    early_tick_.reset();
    runTick(next);
  }
  return true;
}

bool AgentSession::notice(const Notice& n) {
  // One notice per tick: a respawned environment tells the last closed tick's again (docs/faults.md).
  if (static_cast<long long>(n.tick) <= notified_tick_) return true;
  notified_tick_ = n.tick;  // whatever follows, the clock now awaits this agent's report of the tick
  const bool allocation = n.failed_agent < 0;
  const bool partial = n.lost_capability >= 0;
  const bool named = n.real || partial || allocation || n.blocked;
  std::vector<int> pending;
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    if (core_->broken()) return true;
    pending = core_->onFailure(n.failed_agent, named ? &n.tasks : nullptr, n.lost_capability, n.blocked);
    if (core_->broken()) port_.halt();  // it is the victim
  }
  if (n.failed_agent == self_ && !partial && !n.blocked) return true;
  // Only handled once the world state of this tick is in (world()): no calls from here.
  job_ = NegotiationJob{n.tick, n.failed_agent, std::move(pending), n.lost_capability, n.blocked};
  return true;
}

bool AgentSession::award(int task) {
  std::lock_guard<std::mutex> lock(core_mutex_);
  if (task < 0 || core_->broken()) return false;
  core_->award(task);
  return true;
}

std::optional<Reply> AgentSession::replyTo(int task) {
  std::lock_guard<std::mutex> lock(core_mutex_);
  if (left_ || core_->broken()) return std::nullopt;  // a broken agent does not communicate
  return core_->replyTo(task);
}

std::size_t AgentSession::expectedReplies() {
  std::lock_guard<std::mutex> lock(core_mutex_);
  return core_->othersAlive();
}

Reply AgentSession::ownReply(int task) {
  std::lock_guard<std::mutex> lock(core_mutex_);
  return core_->replyTo(task);
}

void AgentSession::awardSelf(int task) {
  std::lock_guard<std::mutex> lock(core_mutex_);
  core_->award(task);
}

void AgentSession::negotiationStarted() {
  std::lock_guard<std::mutex> lock(core_mutex_);
  core_->stateMachine().negotiationStarted();
}

void AgentSession::negotiationEnded() {
  std::lock_guard<std::mutex> lock(core_mutex_);
  core_->stateMachine().negotiationEnded();
}

RepairDecision AgentSession::decideRepair(const NegotiationJob& job) {
  WorldView world;
  glocal::WonTaskInsertion insertion;
  std::uint64_t next_plan_id = 0;
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    world = core_->world();
    insertion = core_->rules().insertion;
    next_plan_id = latest_plan_id_ + 1;
  }
  // Without the core's lock: a lookahead runs a GA, and the inputs' thread must not wait for it.
  return glocal_agent::decideRepair(strategy_.get(), mission_, world, job.pending, job.failed_agent,
                                    job.lost_capability, dispositions_, insertion, job.blocked, lookahead_.get(),
                                    next_plan_id);
}

}  // namespace glocal_agent
