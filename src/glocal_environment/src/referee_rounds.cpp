// The Referee's rules for what the lockstep clock never needed (docs/design.md §16): wall-time
// negotiation rounds that outlast their tick, and tasks a robot's navigation could not reach.
#include "glocal_environment/referee.h"

#include <algorithm>

namespace glocal_environment {

void Referee::openRound(std::uint32_t t) {
  if (!wall_) return;
  round_tick_ = t;
  const std::vector<int> live = world_.liveAgents();
  round_told_.clear();
  round_told_.insert(live.begin(), live.end());
  round_reported_.clear();
}

void Referee::roundTold(std::uint32_t tick, const std::vector<int>& told) {
  if (!round_tick_ || *round_tick_ != tick) return;
  round_told_.clear();
  round_told_.insert(told.begin(), told.end());
}

bool Referee::roundReported(int agent, std::uint32_t tick) {
  if (!round_tick_ || *round_tick_ != tick) return false;
  return round_reported_.insert(agent).second;
}

bool Referee::roundOpen() const {
  if (!round_tick_) return false;
  for (int a : round_told_) {
    if (!world_.broken(a) && !round_reported_.count(a)) return true;
  }
  return false;
}

bool Referee::taskBlocked(int agent, int task, std::uint32_t tick) {
  const int agents = static_cast<int>(mission_.agents.size());
  if (agent < 0 || agent >= agents || task < 0 || task >= static_cast<int>(mission_.tasks.size())) return false;
  if (world_.broken(agent) || world_.complete(task) || !blocked_reports_.insert({agent, task, tick}).second)
    return false;
  blocked_pairs_.insert({agent, task});
  blocked_.push_back(Blocked{agent, task, current_tick_});
  return true;
}

void Referee::announceBlocked(std::uint32_t t, TickOutcome& out) {
  const Blocked b = blocked_.front();
  blocked_.erase(blocked_.begin());
  if (world_.broken(b.agent) || world_.complete(b.task)) return;  // its failure or a completion repaired it
  for (int a : world_.liveAgents()) {
    const auto& r = world_.latest(a);
    if (a != b.agent && r && std::find(r->allocated.begin(), r->allocated.end(), b.task) != r->allocated.end()) return;
  }
  out.failed_agent = b.agent;
  out.cause = FailureCause::Navigation;
  out.kind = FailureExtent::Blocked;
  out.repair_tasks = {b.task};
  FailureRecord record{b.agent, t, "", FailureCause::Navigation, b.detected_tick, FailureExtent::Blocked};
  record.tasks = out.repair_tasks;
  result_.failures.push_back(record);
  if (!world_.othersCanTake(b.agent, {b.task})) {
    abort_ = "no live agent other than " + mission_.agents[b.agent].name + " can take " + mission_.tasks[b.task].name +
             ", which its navigation could not reach";
    finishAborted(out);
    return;
  }
  // Every live agent able to take it has found it blocked: no negotiation or re-plan can place it.
  bool someone = false;
  for (int a : world_.liveAgents()) {
    someone = someone || (!blocked_pairs_.count({a, b.task}) &&
                          glocal::canDo(world_.capabilities(a), mission_.tasks[b.task].capability));
  }
  if (!someone) {
    abort_ = "every live agent that can take " + mission_.tasks[b.task].name + " found it unreachable";
    finishAborted(out);
    return;
  }
  open_failure_ = result_.failures.size() - 1;
}

}  // namespace glocal_environment
