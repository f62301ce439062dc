#include "glocal_environment/referee.h"

namespace glocal_environment {

Referee::Referee(const glocal::Mission& mission, const glocal::RunConfig& config, std::uint64_t seed)
    : mission_(mission),
      config_(config),
      world_(mission),
      injector_(config.failures, seed, config.failure_window_low, config.failure_window_high),
      timing_(glocal::ReplanTiming::of(config)),
      wall_(config.time == glocal::TimeMode::Wall) {
  result_.approach = glocal::name(config.approach);
  result_.seed = seed;
  result_.tick_s = config.tick_s;
  result_.wall = wall_;
  result_.time_scale = config.time_scale;
  // Agents allocate the mission themselves in the round of tick 0: eq. 5's first failure is
  // drawn once that allocation is in place (t_rp = the tick after the round).
  if (config.approach == glocal::Approach::Agents) {
    reschedule_at_.reset();
    round_check_at_ = 0;
  }
}

bool Referee::acceptReport(AgentReport report) {
  const int a = report.agent;
  if (a < 0 || static_cast<std::size_t>(a) >= mission_.agents.size()) return false;
  if (world_.broken(a) || report.tick != current_tick_) return false;
  reports_[a] = std::move(report);
  return true;
}

bool Referee::tickReady() const {
  if (!abort_.empty()) return true;
  for (int a : world_.liveAgents()) {
    if (!reports_.count(a)) return false;
  }
  // Deterministic model: the tick the plan is due at is not closed before the plan is here, so
  // every world state says the same about the re-plan in every run.
  if (replan_pending_ && !replan_effective_ && timing_.mustWaitForPlan(current_tick_, replan_requested_tick_)) {
    return false;
  }
  return true;
}

std::vector<int> Referee::missingReports() const {
  std::vector<int> missing;
  for (int a : world_.liveAgents()) {
    if (!reports_.count(a)) missing.push_back(a);
  }
  return missing;
}

TickOutcome Referee::closeTick() {
  const std::uint32_t t = current_tick_;
  TickOutcome out;
  out.tick = t;
  if (!abort_.empty()) {
    finishAborted(out);
    return out;
  }
  for (const auto& [a, report] : reports_) {
    for (int task : world_.apply(report)) out.violations.emplace_back(a, task);
  }
  reports_.clear();
  // Lockstep: the clock held this tick until the last round was over. Wall time: it may not be.
  const bool round_over = !roundOpen();
  if (round_over) {
    locks_.clearTaskLocks();  // a task lock lasts for the negotiation round
    round_tick_.reset();
  }
  last_closed_tick_ = t;

  if (round_over) classifyLastRound(t);
  // Approach agents: did the last round place every task? (Before eq. 5 is drawn: the initial
  // allocation's t_rp is this tick.)
  if (round_over && round_check_at_ && t >= *round_check_at_) {
    allocationRound(t, out);
    if (out.finished) return out;
  }
  deliverReplan(t, out);
  scheduleFailure(t, out);
  if (world_.missionDone()) {
    out.finished = true;
    result_.makespan_ticks = world_.makespanTicks();
    return out;
  }
  // A failure due while a re-plan is pending waits until the plan is in. A real fault goes
  // first, and waits one tick more after a re-plan, so that every live agent's state shows the
  // new plan when its orphaned tasks are counted.
  // One announcement per tick, and (wall time) one round at a time.
  const bool round = out.allocation_round || !round_over;
  if (!round && !faults_.empty() && !replan_pending_ && !out.replan_delivered)
    announceFault(t, out);
  else if (!round && !blocked_.empty() && !replan_pending_ && !out.replan_delivered)
    announceBlocked(t, out);
  else if (!round && injector_.due(t) && !replan_pending_)
    injectFailure(t, out);
  // Approach agents: whatever a failure round leaves unplaced goes to an allocation round next tick.
  if (config_.approach == glocal::Approach::Agents && out.failed_agent) round_check_at_ = t + 1;
  if (out.finished) return out;
  if (out.failed_agent || out.allocation_round) openRound(t);
  current_tick_ = t + 1;
  return out;
}

// The negotiation round of the last failure is over: nobody called the planner, so the
// survivors repaired it; the next failure is drawn local_repair_ticks later (t_rp = t_f + 3).
// In wall time the repair cost what it took: t_rp is the tick `t` that found the round over.
void Referee::classifyLastRound(std::uint32_t t) {
  if (open_failure_) {
    FailureRecord& f = result_.failures[*open_failure_];
    if (f.repaired_by.empty()) {
      f.repaired_by = "agents";
      ++result_.replans_agents;
      reschedule_at_ = wall_ ? t : f.tick + static_cast<std::uint32_t>(config_.local_repair_ticks);
      if (wall_) f.repaired_tick = t;
    }
    open_failure_.reset();
  }
}

void Referee::deliverReplan(std::uint32_t t, TickOutcome& out) {
  // The re-plan has taken effect: t_rp is its arrival (paper section VI.B).
  if (replan_pending_ && replan_effective_ && (*replan_effective_ == 0 || t >= *replan_effective_)) {
    replan_pending_ = false;
    replan_effective_.reset();
    result_.replan_intervals.push_back({replan_requested_tick_, t});
    locks_.plannerDone();
    reschedule_at_ = t;
    out.replan_delivered = true;
  }
}

void Referee::scheduleFailure(std::uint32_t t, TickOutcome& out) {
  if (reschedule_at_ && t >= *reschedule_at_) {
    injector_.schedule(t, world_.remainingMakespan_s() / config_.tick_s);
    reschedule_at_.reset();
    out.scheduled_failure = injector_.nextTick();
  }
}

// Approach agents: every unfinished task no live agent holds is put to a round of the protocol
// (all of them at tick 0). Without a planner nobody else will place a task, so the mission ends
// when one is left with no live agent both capable and willing (w_i >= 0) to take it, or when
// kMaxFruitlessRounds rounds in a row placed none of their tasks (replies keep missing: t_w, the
// first-replies rules). A real fault waiting to be announced goes first: its round re-places
// what the dead agent held.
void Referee::allocationRound(std::uint32_t t, TickOutcome& out) {
  constexpr int kMaxFruitlessRounds = 10;
  round_check_at_.reset();
  const std::vector<int> unplaced = orphanTasks(-1);
  if (unplaced.empty()) {
    if (!allocated_) {
      allocated_ = true;
      reschedule_at_ = t;  // the initial allocation is in every state of this tick: t_rp
    }
    round_tasks_.clear();
    fruitless_rounds_ = 0;
    return;
  }
  if (!faults_.empty()) {
    round_check_at_ = t + 1;  // after the fault's own round
    return;
  }
  for (int task : unplaced) {
    bool someone = false;
    for (int a : world_.liveAgents()) {
      someone = someone || (glocal::canDo(world_.capabilities(a), mission_.tasks[task].capability) &&
                            config_.dispositionOf(mission_.agents[a].name) >= 0);
    }
    if (!someone) {
      abort_ = "no live agent is capable of and willing to take " + mission_.tasks[task].name +
               " (approach agents: no planner to fall back on)";
      finishAborted(out);
      return;
    }
  }
  fruitless_rounds_ = !round_tasks_.empty() && unplaced == round_tasks_ ? fruitless_rounds_ + 1 : 0;
  if (fruitless_rounds_ >= kMaxFruitlessRounds) {
    abort_ = "no agent took " + mission_.tasks[unplaced.front()].name + " in " + std::to_string(kMaxFruitlessRounds) +
             " rounds in a row (approach agents: " + std::to_string(unplaced.size()) + " task(s) unplaced)";
    finishAborted(out);
    return;
  }
  round_tasks_ = unplaced;
  out.allocation_round = true;
  out.repair_tasks = unplaced;
  round_check_at_ = t + 1;
}

bool Referee::partialFailure(std::uint32_t t, TickOutcome& out) {
  const auto candidates = world_.partialFailureCandidates();
  if (candidates.empty()) return false;
  const auto [victim, capability] = injector_.injectPartial(candidates);
  out.repair_tasks = world_.pendingNeeding(victim, capability);
  world_.loseCapability(victim, capability);
  FailureRecord record{victim, t, "", FailureCause::Injected, t};
  record.kind = FailureExtent::Partial;
  record.capability = capability;
  record.tasks = out.repair_tasks;
  result_.failures.push_back(record);
  open_failure_ = result_.failures.size() - 1;
  out.failed_agent = victim;
  out.kind = FailureExtent::Partial;
  out.capability = capability;
  return true;
}

void Referee::injectFailure(std::uint32_t t, TickOutcome& out) {
  // The kind first: failure_kind full draws nothing more than the paper's injector, so its runs
  // are the same as before partial failures existed.
  const glocal::FailureKind kind = config_.failure_kind;
  if (kind == glocal::FailureKind::Partial || (kind == glocal::FailureKind::Mixed && injector_.drawPartial())) {
    if (partialFailure(t, out)) return;
    // Nobody can lose a capability without making the mission infeasible or the failure empty:
    // partial waits for a tick where one can, mixed falls back to a full failure.
    if (kind == glocal::FailureKind::Partial) return;
  }
  const std::vector<int> candidates = world_.failureCandidates();
  if (candidates.empty()) return;  // nobody executing can fail without making it infeasible: try next tick
  const int victim = injector_.inject(candidates);
  world_.markBroken(victim);
  locks_.releaseTasksOf(mission_.agents[victim].name);  // none today: task locks were just cleared
  FailureRecord record{victim, t, "", FailureCause::Injected, t};
  // The survivors take the victim's allocation from the world state (current task first).
  if (world_.latest(victim)) record.tasks = world_.latest(victim)->allocated;
  result_.failures.push_back(record);
  open_failure_ = result_.failures.size() - 1;
  out.failed_agent = victim;
}

bool Referee::agentLeft(int agent, FailureCause cause) {
  if (agent < 0 || static_cast<std::size_t>(agent) >= mission_.agents.size() || world_.broken(agent)) return false;
  world_.markBroken(agent);
  reports_.erase(agent);  // a state it sent for the tick being collected no longer counts
  const std::string& name = mission_.agents[agent].name;
  locks_.releaseTasksOf(name);
  if (replan_pending_ && !replan_effective_ && locks_.plannerHolder() == name) replan_orphaned_ = true;
  faults_.push_back(Fault{agent, cause, current_tick_});
  return true;
}

std::optional<std::uint32_t> Referee::takeOrphanedReplan() {
  if (!replan_orphaned_ || !replan_pending_ || replan_effective_) return std::nullopt;
  replan_orphaned_ = false;
  return replan_requested_tick_;
}

void Referee::finishAborted(TickOutcome& out) {
  result_.aborted = abort_;
  result_.makespan_ticks = world_.makespanTicks();
  out.finished = true;
  out.aborted = abort_;
}

void Referee::abort(const std::string& why) {
  if (abort_.empty()) abort_ = why;
}

// Every unfinished task that no live agent's latest state holds: the dead agent's pending tasks
// (its last allocation, in its order, first), then anything else left without an owner — a task
// it had just been awarded, one a negotiator died before negotiating, one the last re-plan gave
// to an agent that died before adopting it — in task order.
std::vector<int> Referee::orphanTasks(int dead) const {
  std::vector<bool> held(mission_.tasks.size(), false);
  for (int a : world_.liveAgents()) {
    const auto& r = world_.latest(a);
    if (!r) continue;
    for (int task : r->allocated) held[task] = true;
    if (r->current_task >= 0) held[r->current_task] = true;
  }
  std::vector<int> orphans;
  std::vector<bool> taken(mission_.tasks.size(), false);
  auto add = [&](int task) {
    if (world_.complete(task) || held[task] || taken[task]) return;
    taken[task] = true;
    orphans.push_back(task);
  };
  if (dead >= 0 && world_.latest(dead)) {
    for (int task : world_.latest(dead)->allocated) add(task);
  }
  for (std::size_t task = 0; task < mission_.tasks.size(); ++task) add(static_cast<int>(task));
  return orphans;
}

void Referee::announceFault(std::uint32_t t, TickOutcome& out) {
  const Fault fault = faults_.front();
  faults_.erase(faults_.begin());
  out.failed_agent = fault.agent;
  out.cause = fault.cause;
  out.repair_tasks = orphanTasks(fault.agent);
  FailureRecord record{fault.agent, t, "", fault.cause, fault.detected_tick};
  record.tasks = out.repair_tasks;
  result_.failures.push_back(record);
  // A task no survivor can do ends the mission here, with the result so far: neither the
  // negotiation nor the planner could place it.
  // Linked tasks go as one unit, which one live agent must be able to do whole.
  glocal::CapabilityMask live = 0;
  for (int a : world_.liveAgents()) live |= world_.capabilities(a);
  for (int task : out.repair_tasks) {
    const bool lone_ok = glocal::canDo(live, mission_.tasks[task].capability);
    if (lone_ok && world_.othersCanTake(-1, {task})) continue;
    abort_ = (lone_ok ? "no live agent can do every task linked by precedence to " + mission_.tasks[task].name
                      : "no live agent has capability '" + mission_.capabilities[mission_.tasks[task].capability] + "' for " +
                            mission_.tasks[task].name) +
             " after " + mission_.agents[fault.agent].name + "'s " + name(fault.cause);
    finishAborted(out);
    return;
  }
  // Nothing to repair (it had finished its tasks): no negotiation round to classify.
  if (!out.repair_tasks.empty()) open_failure_ = result_.failures.size() - 1;
}

bool Referee::planArrived(std::uint64_t plan_id, std::uint32_t requested_tick, std::uint32_t effective_tick) {
  if (plan_id == 0 || !replan_pending_ || requested_tick != replan_requested_tick_) return false;
  replan_effective_ = effective_tick;
  return true;
}

LockResult Referee::lockTask(const std::string& agent, const std::string& task, bool acquire) {
  return acquire ? locks_.acquireTask(agent, task) : locks_.releaseTask(agent, task);
}

LockResult Referee::lockPlanner(const std::string& agent, bool acquire) {
  if (!acquire) {
    const LockResult r = locks_.releasePlanner(agent);
    // The holder gave up before its plan came (the planner could not be reached after every
    // retry): the tasks it stopped everybody for would never be placed.
    if (r.granted && replan_pending_ && !replan_effective_) {
      abort("the re-plan requested at tick " + std::to_string(replan_requested_tick_) + " by " + agent +
            " was never served (planner unreachable)");
    }
    return r;
  }
  const bool was_free = !locks_.plannerLocked();
  const LockResult r = locks_.acquirePlanner(agent);
  if (r.granted && was_free) {
    replan_pending_ = true;
    replan_requested_tick_ = last_closed_tick_;
    replan_effective_.reset();
    ++result_.replans_planner;
    if (open_failure_) result_.failures[*open_failure_].repaired_by = "planner";
  }
  return r;
}

}  // namespace glocal_environment
