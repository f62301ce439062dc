#include "glocal_environment/world_book.h"

#include <algorithm>

#include "glocal_core/route_time.h"

namespace glocal_environment {

WorldBook::WorldBook(const glocal::Mission& mission)
    : mission_(mission),
      groups_(glocal::missionGroups(mission)),
      arrival_(mission.agents.size()),
      latest_(mission.agents.size()),
      broken_(mission.agents.size(), false),
      lost_(mission.agents.size(), 0),
      completion_(mission.tasks.size()),
      stretch_(mission.agents.size()) {}

std::vector<int> WorldBook::apply(const AgentReport& report) {
  std::vector<int> violations;
  for (int task : report.completed_now) {
    ++executions_;
    if (!glocal::canDo(capabilities(report.agent), mission_.tasks[task].capability)) {
      violations.push_back(task);
    }
    if (!completion_[task]) {
      Completion c{report.agent, report.tick, report.tick, report.tick};
      const Stretch& s = stretch_[report.agent];
      if (s.task == task) {
        c.travel_start_tick = s.since;
        c.work_start_tick = s.working_since.value_or(report.tick);
      }
      completion_[task] = c;
      ++completed_count_;
    }
  }
  if (!mission_.depots.empty()) {
    const bool there = report.allocated.empty() && glocal::depotDistance_m(mission_, report.position) <= 1e-9;
    auto& arrival = arrival_[report.agent];
    if (!there) arrival.reset();
    else if (!arrival) arrival = report.tick;
  }
  Stretch& s = stretch_[report.agent];
  if (report.current_task != s.task) s = Stretch{report.current_task, report.tick, std::nullopt};
  if (s.task >= 0 && !s.working_since && report.work_done_s > 0) s.working_since = report.tick;
  latest_[report.agent] = report;
  return violations;
}

void WorldBook::markBroken(int agent) { broken_[agent] = true; }

void WorldBook::loseCapability(int agent, int capability) {
  lost_[agent] |= glocal::CapabilityMask{1} << capability;
}

glocal::CapabilityMask WorldBook::capabilities(int agent) const {
  return mission_.agents[agent].capabilities & ~lost_[agent];
}

std::vector<int> WorldBook::liveAgents() const {
  std::vector<int> live;
  for (std::size_t a = 0; a < broken_.size(); ++a) {
    if (!broken_[a]) live.push_back(static_cast<int>(a));
  }
  return live;
}

std::uint32_t WorldBook::makespanTicks() const {
  std::uint32_t last = 0;
  bool any = false;
  for (const auto& c : completion_) {
    if (c) {
      last = std::max(last, c->tick);
      any = true;
    }
  }
  if (!mission_.depots.empty()) {
    for (int a : liveAgents()) {
      if (arrival_[a]) {
        last = std::max(last, *arrival_[a]);
        any = true;
      }
    }
  }
  return any ? last + 1 : 0;
}

bool WorldBook::missionDone() const {
  if (!allComplete()) return false;
  if (mission_.depots.empty()) return true;
  for (int a : liveAgents()) {
    if (!arrival_[a]) return false;
  }
  return true;
}

std::vector<bool> WorldBook::completedFlags() const {
  std::vector<bool> done(completion_.size());
  for (std::size_t t = 0; t < done.size(); ++t) done[t] = completion_[t].has_value();
  return done;
}

bool WorldBook::othersCanTake(int except, const std::vector<int>& tasks) const {
  const std::vector<bool> done = completedFlags();
  const auto live = liveAgents();
  for (int task : tasks) {
    if (done[task]) continue;
    const glocal::CapabilityMask needs = glocal::unitNeeds(mission_, glocal::pendingUnit(groups_, task, done));
    bool someone = false;
    for (int b : live) someone = someone || (b != except && (capabilities(b) & needs) == needs);
    if (!someone) return false;
  }
  return true;
}

double WorldBook::remainingMakespan_s() const {
  double worst = 0.0;
  for (int a : liveAgents()) {
    const auto& r = latest_[a];
    if (!r) continue;
    // m_D counts to the last completion, as the makespan does: the robots do not drive home (with
    // destination depots they do drive there, and the makespan counts the arrival).
    const double time = glocal::remainingAgentTime_s(mission_, a, r->position, r->allocated, r->current_task, r->work_done_s);
    worst = std::max(worst, time);
  }
  return worst;
}

std::vector<int> WorldBook::failureCandidates() const {
  std::vector<int> candidates;
  std::vector<int> unfinished;
  for (std::size_t t = 0; t < completion_.size(); ++t) {
    if (!completion_[t]) unfinished.push_back(static_cast<int>(t));
  }
  for (int a : liveAgents()) {
    const auto& r = latest_[a];
    if (!r || r->allocated.empty()) continue;
    if (othersCanTake(a, unfinished)) candidates.push_back(a);
  }
  return candidates;
}

std::vector<int> WorldBook::pendingNeeding(int agent, int capability) const {
  std::vector<int> tasks;
  const auto& r = latest_[agent];
  if (!r) return tasks;
  const glocal::CapabilityMask bit = glocal::CapabilityMask{1} << capability;
  const std::vector<bool> done = completedFlags();
  for (int task : r->allocated) {
    if (!done[task] && (glocal::unitNeeds(mission_, glocal::pendingUnit(groups_, task, done)) & bit)) tasks.push_back(task);
  }
  return tasks;
}

std::vector<std::pair<int, int>> WorldBook::partialFailureCandidates() const {
  std::vector<std::pair<int, int>> candidates;
  const auto live = liveAgents();
  for (int a : live) {
    const auto& r = latest_[a];
    if (!r || r->allocated.empty()) continue;
    const glocal::CapabilityMask own = capabilities(a);
    for (std::size_t c = 0; c < mission_.capabilities.size(); ++c) {
      const glocal::CapabilityMask bit = glocal::CapabilityMask{1} << c;
      if (!(own & bit) || own == bit) continue;  // it must keep something to work with
      const std::vector<int> tasks = pendingNeeding(a, static_cast<int>(c));
      if (!tasks.empty() && othersCanTake(a, tasks)) candidates.emplace_back(a, static_cast<int>(c));
    }
  }
  return candidates;
}

}  // namespace glocal_environment
