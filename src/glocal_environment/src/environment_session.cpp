#include "glocal_environment/environment_session.h"

#include <algorithm>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace glocal_environment {

EnvironmentSession::EnvironmentSession(const glocal::Mission& mission, const glocal::RunConfig& config,
                                       std::uint64_t seed, double now_s)
    : mission_(mission), config_(config), referee_(mission, config, seed), last_progress_s_(now_s) {}

namespace {
bool validTask(const glocal::Mission& m, int task) { return task >= 0 && task < static_cast<int>(m.tasks.size()); }
}  // namespace

bool EnvironmentSession::validReport(const AgentReport& r) const {
  const auto finite = [](double v) { return std::isfinite(v); };
  if (r.agent < 0 || r.agent >= static_cast<int>(mission_.agents.size())) return false;
  if (!finite(r.position.x) || !finite(r.position.y) || !finite(r.work_done_s) || r.work_done_s < 0.0) return false;
  if (r.mode > kMaxMode || (r.current_task != -1 && !validTask(mission_, r.current_task))) return false;
  for (int t : r.allocated) {
    if (!validTask(mission_, t)) return false;
  }
  for (int t : r.completed_now) {
    if (!validTask(mission_, t)) return false;
  }
  return true;
}

bool EnvironmentSession::acceptReport(AgentReport report) {
  if (!validReport(report)) return false;
  std::lock_guard<std::mutex> lock(mutex_);
  JournalEntry entry{JournalEntry::Kind::Report};
  if (journal_) entry.report = report;
  if (finished_ || !referee_.acceptReport(std::move(report))) return false;
  journal(entry);
  return true;
}

bool EnvironmentSession::planArrived(std::uint64_t plan_id, std::uint32_t requested_tick,
                                     std::uint32_t effective_tick) {
  bool arrived = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_) return false;
    arrived = referee_.planArrived(plan_id, requested_tick, effective_tick);
    if (plan_id == 0) ++planner_starts_;
    if (arrived || plan_id == 0) {
      JournalEntry entry{JournalEntry::Kind::Plan};
      entry.plan_id = plan_id;
      entry.tick = requested_tick;
      entry.effective_tick = effective_tick;
      journal(entry);
    }
  }
  plan_cv_.notify_all();
  return arrived;
}

bool EnvironmentSession::mayLock(const std::string& agent) const {
  const int a = mission_.agentIndex(agent);
  return a >= 0 && !referee_.world().broken(a);
}

LockResult EnvironmentSession::lockTask(const std::string& agent, const std::string& task, bool acquire) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || !mayLock(agent) || mission_.taskIndex(task) < 0) return LockResult{false, ""};  // refused
  const LockResult r = referee_.lockTask(agent, task, acquire);
  if (r.granted) {
    JournalEntry entry{JournalEntry::Kind::TaskLock};
    entry.agent = mission_.agentIndex(agent);
    entry.task = mission_.taskIndex(task);
    entry.acquire = acquire;
    journal(entry);
  }
  return r;
}

EnvironmentSession::PlannerLock EnvironmentSession::lockPlanner(const std::string& agent, bool acquire) {
  std::lock_guard<std::mutex> lock(mutex_);
  PlannerLock out;
  if (finished_ || !mayLock(agent)) return out;  // refused: not granted, nothing changes
  const bool was_pending = referee_.replanPending();
  out.result = referee_.lockPlanner(agent, acquire);
  if (out.result.granted) {
    JournalEntry entry{JournalEntry::Kind::PlannerLock};
    entry.agent = mission_.agentIndex(agent);
    entry.acquire = acquire;
    journal(entry);
  }
  out.started_replan = acquire && !was_pending && referee_.replanPending();
  out.tick = referee_.replanRequestedTick();
  return out;
}

std::optional<Departure> EnvironmentSession::agentLeft(int agent, FailureCause cause) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || !referee_.agentLeft(agent, cause)) return std::nullopt;
  JournalEntry entry{JournalEntry::Kind::Left};
  entry.agent = agent;
  entry.cause = cause;
  journal(entry);
  Departure d;
  d.tick = referee_.collectingTick();
  d.before_start = !ticking_;
  if (d.before_start) gone_before_start_.push_back(mission_.agents[agent].name);
  d.gone_before_start = gone_before_start_;
  d.orphaned_replan = referee_.takeOrphanedReplan();
  if (barrier_) {
    auto& awaited = barrier_->awaited;
    awaited.erase(std::remove(awaited.begin(), awaited.end(), mission_.agents[agent].name), awaited.end());
  }
  return d;
}

void EnvironmentSession::announced(std::uint32_t tick, const std::vector<std::string>& told) {
  std::lock_guard<std::mutex> lock(mutex_);
  barrier_ = BarrierState{tick, {}};
  JournalEntry entry{JournalEntry::Kind::Announced};
  entry.tick = tick;
  // One told and then declared failed before this (a hung agent) is awaited no more.
  for (const std::string& name : told) {
    const int a = mission_.agentIndex(name);
    if (a >= 0 && !referee_.world().broken(a)) {
      barrier_->awaited.push_back(name);
      entry.told.push_back(a);
    }
  }
  referee_.roundTold(tick, entry.told);
  journal(entry);
}

bool EnvironmentSession::taskBlocked(int agent, int task, std::uint32_t tick) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || !referee_.taskBlocked(agent, task, tick)) return false;
  JournalEntry entry{JournalEntry::Kind::Blocked};
  entry.agent = agent;
  entry.task = task;
  entry.tick = tick;
  journal(entry);
  return true;
}

bool EnvironmentSession::roundReported(int agent, std::uint32_t tick) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || agent < 0 || agent >= static_cast<int>(mission_.agents.size())) return false;
  if (!referee_.roundReported(agent, tick)) return false;
  JournalEntry entry{JournalEntry::Kind::RoundReported};
  entry.agent = agent;
  entry.tick = tick;
  journal(entry);
  return true;
}

std::optional<BarrierState> EnvironmentSession::barrierState() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return barrier_;
}

bool EnvironmentSession::abortUnservedReplan(std::uint32_t tick) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || !awaitingPlan()) return false;
  referee_.abort("the re-plan of tick " + std::to_string(tick) + " was never served (planner unreachable)");
  JournalEntry entry{JournalEntry::Kind::AbortReplan};
  entry.tick = tick;
  journal(entry);
  return true;
}

std::optional<TickOutcome> EnvironmentSession::closeTick(double now_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || !referee_.tickReady()) return std::nullopt;
  last_progress_s_ = now_s;
  TickOutcome out = referee_.closeTick();
  ticking_ = true;
  journal(JournalEntry{JournalEntry::Kind::Close});
  return out;
}

void EnvironmentSession::journal(const JournalEntry& entry) {
  if (journal_) journal_(journalLine(entry));
}

void EnvironmentSession::journalTo(std::function<void(const std::string&)> sink) {
  std::lock_guard<std::mutex> lock(mutex_);
  journal_ = std::move(sink);
}

void EnvironmentSession::markReady() {
  std::lock_guard<std::mutex> lock(mutex_);
  ready_ = true;
}

bool EnvironmentSession::ready() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return ready_;
}

std::vector<bool> EnvironmentSession::brokenAgents() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<bool> broken;
  for (std::size_t a = 0; a < mission_.agents.size(); ++a)
    broken.push_back(referee_.world().broken(static_cast<int>(a)));
  return broken;
}

std::vector<std::string> EnvironmentSession::goneBeforeStart() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return gone_before_start_;
}

int EnvironmentSession::plannerStarts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return planner_starts_;
}

std::string Stall::waitingFor(const glocal::Mission& mission) const {
  return missing.empty() ? "none" : mission.agentList(missing);
}

std::string Stall::why(const glocal::Mission& mission) const {
  if (!ready) return "stalled before the start: not all nodes connected";
  const std::string at = "stalled at tick " + std::to_string(tick);
  return missing.empty() ? at : at + " waiting for " + mission.agentList(missing);
}

std::optional<Stall> EnvironmentSession::stalled(double now_s, bool waiting_for_planner_only) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return std::nullopt;
  // Once plan 0 is out, tick 0 must come within stall_timeout_s like any other tick.
  if (!ticking_ && (waiting_for_planner_only || (ready_ && planner_starts_ == 0))) last_progress_s_ = now_s;
  const double idle = now_s - last_progress_s_;
  if (idle < config_.stall_timeout_s) return std::nullopt;
  return Stall{idle, referee_.collectingTick(), referee_.missingReports(), ready_};
}

std::vector<int> EnvironmentSession::tellInOrder(const TickOutcome& out,
                                                 const std::function<Delivery(int agent)>& tell) const {
  std::vector<int> told;
  for (int a : noticeOrder(out)) {
    if (finished()) break;
    if (tell(a) != Delivery::Failed) told.push_back(a);
  }
  return told;
}

std::vector<int> EnvironmentSession::noticeOrder(const TickOutcome& out) const {
  const int victim = out.failed_agent ? *out.failed_agent : -1;  // -1: an allocation round
  const bool real = out.cause != FailureCause::Injected;
  std::vector<int> order;
  if (!real && victim >= 0) order.push_back(victim);
  std::lock_guard<std::mutex> lock(mutex_);
  for (int a : referee_.world().liveAgents()) {
    if (a != victim || real) order.push_back(a);
  }
  return order;
}

std::string EnvironmentSession::noticeLine(const TickOutcome& out) const {
  std::lock_guard<std::mutex> lock(mutex_);
  char line[512];
  if (out.allocation_round) {
    std::snprintf(line, sizeof line, "allocation round at tick %u, %zu task(s) to place", out.tick,
                  out.repair_tasks.size());
    return line;
  }
  const std::string& name = mission_.agents[*out.failed_agent].name;
  if (out.kind == FailureExtent::Blocked) {
    std::snprintf(line, sizeof line,
                  "%s's navigation could not reach %s; announced at tick %u, the others negotiate it", name.c_str(),
                  mission_.tasks[out.repair_tasks.front()].name.c_str(), out.tick);
  } else if (out.kind == FailureExtent::Partial) {
    std::snprintf(line, sizeof line, "%s loses capability '%s' at tick %u (%d of %d), %zu task(s) to repair",
                  name.c_str(), mission_.capabilities[out.capability].c_str(), out.tick, referee_.failuresInjected(),
                  referee_.failuresPlanned(), out.repair_tasks.size());
  } else if (out.cause != FailureCause::Injected) {
    std::snprintf(line, sizeof line, "%s's failure (%s) announced at tick %u, %zu task(s) to repair", name.c_str(),
                  glocal_environment::name(out.cause), out.tick, out.repair_tasks.size());
  } else {
    std::snprintf(line, sizeof line, "%s fails at tick %u (%d of %d)", name.c_str(), out.tick,
                  referee_.failuresInjected(), referee_.failuresPlanned());
  }
  return line;
}

WorldSnapshot EnvironmentSession::snapshot(std::uint32_t tick) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const WorldBook& book = referee_.world();
  WorldSnapshot w;
  w.tick = tick;
  for (std::size_t a = 0; a < mission_.agents.size(); ++a) {
    const int i = static_cast<int>(a);
    w.agents.push_back(WorldSnapshot::Agent{book.latest(i), book.broken(i), book.lost(i)});
  }
  for (std::size_t t = 0; t < mission_.tasks.size(); ++t) w.completed.push_back(book.complete(static_cast<int>(t)));
  w.replan_pending = referee_.replanPending();
  w.replan_requested_tick = referee_.replanRequestedTick();
  return w;
}

std::optional<MissionResult> EnvironmentSession::finish(double wall_time_s) { return end(wall_time_s, nullptr); }

std::optional<MissionResult> EnvironmentSession::finishEarly(double wall_time_s, const std::string& why) {
  return end(wall_time_s, &why);
}

std::optional<MissionResult> EnvironmentSession::end(double wall_time_s, const std::string* why, bool shut_down) {
  std::optional<MissionResult> result;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_) return std::nullopt;
    finished_ = true;
    result = referee_.result();
    result->wall_time_s = wall_time_s;
    if (why) {  // ended early: what was done so far, and why
      result->aborted = *why;
      if (shut_down) {
        result->aborted += "shut down before the end, while tick " + std::to_string(referee_.collectingTick()) +
                           " was being collected";
      }
      result->makespan_ticks = referee_.world().makespanTicks();
    }
    if (!shut_down) {  // a shutdown ends the launch: nobody resumes from it
      JournalEntry entry{JournalEntry::Kind::End};
      entry.wall_time_s = wall_time_s;
      if (why) entry.why = *why;
      journal(entry);
    }
  }
  plan_cv_.notify_all();
  return result;
}

std::optional<MissionResult> EnvironmentSession::finishShutDown(double wall_time_s, const std::string& cause) {
  return end(wall_time_s, &cause, /*shut_down=*/true);
}

void EnvironmentSession::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    finished_ = true;
  }
  plan_cv_.notify_all();
}

bool EnvironmentSession::awaitingPlan() const { return referee_.replanPending() && !referee_.planIn(); }

bool EnvironmentSession::awaitPlan(int starts_at_request, double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  plan_cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                    [&] { return finished_ || !awaitingPlan() || planner_starts_ != starts_at_request; });
  return !finished_ && !awaitingPlan();
}

bool EnvironmentSession::pause(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  plan_cv_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return finished_.load(); });
  return !finished_ && awaitingPlan();
}

}  // namespace glocal_environment
