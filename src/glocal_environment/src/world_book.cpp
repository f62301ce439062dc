#include "glocal_environment/world_book.h"

#include <algorithm>

namespace glocal_environment {

WorldBook::WorldBook(const glocal::Mission& mission)
    : mission_(mission),
      latest_(mission.agents.size()),
      broken_(mission.agents.size(), false),
      completion_(mission.tasks.size()) {}

std::vector<int> WorldBook::apply(const AgentReport& report) {
  std::vector<int> violations;
  for (int task : report.completed_now) {
    ++executions_;
    if (!glocal::canDo(mission_.agents[report.agent].capabilities, mission_.tasks[task].capability)) {
      violations.push_back(task);
    }
    if (!completion_[task]) {
      completion_[task] = Completion{report.agent, report.tick};
      ++completed_count_;
    }
  }
  latest_[report.agent] = report;
  return violations;
}

void WorldBook::markBroken(int agent) { broken_[agent] = true; }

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
    double time = 0.0;
    glocal::Vec2 at = r->position;
    bool first = true;
    for (int task : r->allocated) {
      const glocal::Task& t = mission_.tasks[task];
      time += glocal::distance(at, t.position) / mission_.v_max + t.duration_s;
      if (first && task == r->current_task) time -= std::min(r->work_done_s, t.duration_s);
      first = false;
      at = t.position;
    }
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
      if (b != a) others |= mission_.agents[b].capabilities;
    }
    bool feasible = true;
    for (std::size_t t = 0; t < completion_.size() && feasible; ++t) {
      feasible = completion_[t] || glocal::canDo(others, mission_.tasks[t].capability);
    }
    if (feasible) candidates.push_back(a);
  }
  return candidates;
}

}  // namespace glocal_environment
