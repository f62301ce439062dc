#include "glocal_environment/referee.h"

namespace glocal_environment {

Referee::Referee(const glocal::Mission& mission, const glocal::RunConfig& config, std::uint64_t seed)
    : mission_(mission),
      config_(config),
      world_(mission),
      injector_(config.failures, seed, config.failure_window_low, config.failure_window_high),
      timing_(glocal::ReplanTiming::of(config)) {
  result_.approach = glocal::name(config.approach);
  result_.seed = seed;
  result_.tick_s = config.tick_s;
}

bool Referee::acceptReport(AgentReport report) {
  const int a = report.agent;
  if (a < 0 || static_cast<std::size_t>(a) >= mission_.agents.size()) return false;
  if (world_.broken(a) || report.tick != current_tick_) return false;
  reports_[a] = std::move(report);
  return true;
}

bool Referee::tickReady() const {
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
  for (const auto& [a, report] : reports_) {
    for (int task : world_.apply(report)) out.violations.emplace_back(a, task);
  }
  reports_.clear();
  locks_.clearTaskLocks();  // a task lock lasts for the negotiation round of one tick
  last_closed_tick_ = t;

  // The negotiation round of the last failure is over: nobody called the planner, so the
  // survivors repaired it; the next failure is drawn local_repair_ticks later (t_rp = t_f + 3).
  if (open_failure_) {
    FailureRecord& f = result_.failures[*open_failure_];
    if (f.repaired_by.empty()) {
      f.repaired_by = "agents";
      ++result_.replans_agents;
      reschedule_at_ = f.tick + static_cast<std::uint32_t>(config_.local_repair_ticks);
    }
    open_failure_.reset();
  }
  // The re-plan has taken effect: t_rp is its arrival (paper section VI.B).
  if (replan_pending_ && replan_effective_ && (*replan_effective_ == 0 || t >= *replan_effective_)) {
    replan_pending_ = false;
    replan_effective_.reset();
    locks_.plannerDone();
    reschedule_at_ = t;
    out.replan_delivered = true;
  }
  if (reschedule_at_ && t >= *reschedule_at_) {
    injector_.schedule(t, world_.remainingMakespan_s() / config_.tick_s);
    reschedule_at_.reset();
    out.scheduled_failure = injector_.nextTick();
  }
  if (world_.allComplete()) {
    out.finished = true;
    result_.makespan_ticks = world_.makespanTicks();
    return out;
  }
  // A failure due while a re-plan is pending waits until the plan is in.
  if (injector_.due(t) && !replan_pending_) injectFailure(t, out);
  current_tick_ = t + 1;
  return out;
}

void Referee::injectFailure(std::uint32_t t, TickOutcome& out) {
  const std::vector<int> candidates = world_.failureCandidates();
  if (candidates.empty()) return;  // nobody executing can fail without making it infeasible: try next tick
  const int victim = injector_.inject(candidates);
  world_.markBroken(victim);
  locks_.releaseTasksOf(mission_.agents[victim].name);  // none today: task locks were just cleared
  result_.failures.push_back(FailureRecord{victim, t, ""});
  open_failure_ = result_.failures.size() - 1;
  out.failed_agent = victim;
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
  if (!acquire) return locks_.releasePlanner(agent);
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
