#include "glocal_core/shared_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace glocal {

void SharedSchedule::checkPeriod(double period_s) {
  if (!(period_s > 0.0) || !std::isfinite(period_s))
    throw std::invalid_argument("shared timer: period " + std::to_string(period_s) + " s must be > 0");
}

void SharedSchedule::add(Id id, double period_s, double now_s, bool started) {
  checkPeriod(period_s);
  members_[id] = Member{period_s, now_s + period_s, started};
}

void SharedSchedule::start(Id id, double now_s) {
  auto it = members_.find(id);
  if (it == members_.end() || it->second.started) return;
  it->second.started = true;
  it->second.due_s = now_s + it->second.period_s;
}

void SharedSchedule::stop(Id id) {
  auto it = members_.find(id);
  if (it != members_.end()) it->second.started = false;
}

void SharedSchedule::remove(Id id) { members_.erase(id); }

bool SharedSchedule::started(Id id) const {
  auto it = members_.find(id);
  return it != members_.end() && it->second.started;
}

bool SharedSchedule::anyStarted() const {
  return std::any_of(members_.begin(), members_.end(), [](const auto& m) { return m.second.started; });
}

std::vector<SharedSchedule::Id> SharedSchedule::due(double now_s) {
  std::vector<Id> fired;
  for (auto& [id, m] : members_) {
    if (!m.started || m.due_s > now_s + kEarly * m.period_s) continue;
    fired.push_back(id);
    // Whole periods past now (at least one): the next due time stays on the member's own phase.
    m.due_s += m.period_s * std::max(1.0, std::floor((now_s - m.due_s) / m.period_s) + 1.0);
  }
  return fired;
}

}  // namespace glocal
