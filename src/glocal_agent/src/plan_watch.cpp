#include "glocal_agent/plan_watch.h"

#include <algorithm>
#include <chrono>

namespace glocal_agent {

void PlanWatch::planSeen(std::uint64_t plan_id, std::uint32_t requested_tick) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (plan_id > 0) served_request_tick_ = std::max<long long>(served_request_tick_, requested_tick);
    else ++planner_starts_;
  }
  cv_.notify_all();
}

int PlanWatch::plannerStarts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return planner_starts_;
}

void PlanWatch::requestAccepted(int starts_when_sent) {
  std::lock_guard<std::mutex> lock(mutex_);
  planner_starts_at_request_ = starts_when_sent;
}

void PlanWatch::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
}

std::optional<PlanWatch::Outcome> PlanWatch::settled(std::uint32_t tick) const {
  if (stopping_) return Outcome::Stopping;
  if (served_request_tick_ >= static_cast<long long>(tick)) return Outcome::Served;
  if (planner_starts_ != planner_starts_at_request_) return Outcome::PlannerRestarted;
  return std::nullopt;
}

PlanWatch::Outcome PlanWatch::await(std::uint32_t tick, double timeout_s, double probe_s,
                                    const std::function<bool()>& planner_up) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  const auto probe = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(probe_s));
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    if (const auto outcome = settled(tick)) return *outcome;
    const auto now = Clock::now();
    if (now >= deadline) return Outcome::TimedOut;
    if (cv_.wait_until(lock, std::min(deadline, now + probe), [&] { return settled(tick).has_value(); })) continue;
    lock.unlock();
    const bool up = planner_up();
    lock.lock();
    if (!up && !settled(tick)) return Outcome::PlannerGone;
  }
}

bool PlanWatch::pause(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return stopping_; });
  return !stopping_;
}

const char* name(PlanWatch::Outcome outcome) {
  switch (outcome) {
    case PlanWatch::Outcome::Served: return "served";
    case PlanWatch::Outcome::Stopping: return "stopping";
    case PlanWatch::Outcome::PlannerRestarted: return "the planner restarted";
    case PlanWatch::Outcome::PlannerGone: return "the planner is gone";
    case PlanWatch::Outcome::TimedOut: return "timed out";
  }
  return "?";
}

}  // namespace glocal_agent
