#include "glocal_environment/world_book.h"

#include <algorithm>

#include "glocal_core/route_time.h"

namespace glocal_environment {

WorldBook::WorldBook(const glocal::Mission& mission)
    : mission_(mission),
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
  return any ? last + 1 : 0;
}

double WorldBook::remainingMakespan_s() const {
  double worst = 0.0;
  for (int a : liveAgents()) {
    const auto& r = latest_[a];
    if (!r) continue;
    // m_D counts to the last completion, as the makespan does: the robots do not drive home.
    const double time = glocal::remainingRouteTime_s(mission_, r->position, r->allocated, r->current_task,
                                                     r->work_done_s, glocal::WayHome::Excluded, r->position);
    worst = std::max(worst, time);
  }
  return worst;
}

std::vector<int> WorldBook::failureCandidates() const {
  std::vector<int> candidates;
  const auto live = liveAgents();
  for (int a : live) {
    const auto& r = latest_[a];
    if (!r || r->allocated.empty()) continue;
    glocal::CapabilityMask others = 0;
    for (int b : live) {
      if (b != a) others |= capabilities(b);
    }
    bool feasible = true;
    for (std::size_t t = 0; t < completion_.size() && feasible; ++t) {
      feasible = completion_[t] || glocal::canDo(others, mission_.tasks[t].capability);
    }
    if (feasible) candidates.push_back(a);
  }
  return candidates;
}

std::vector<int> WorldBook::pendingNeeding(int agent, int capability) const {
  std::vector<int> tasks;
  const auto& r = latest_[agent];
  if (!r) return tasks;
  for (int task : r->allocated) {
    if (!completion_[task] && mission_.tasks[task].capability == capability) tasks.push_back(task);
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
      if (pendingNeeding(a, static_cast<int>(c)).empty()) continue;
      bool other = false;
      for (int b : live) other = other || (b != a && (capabilities(b) & bit));
      if (other) candidates.emplace_back(a, static_cast<int>(c));
    }
  }
  return candidates;
}

}  // namespace glocal_environment
