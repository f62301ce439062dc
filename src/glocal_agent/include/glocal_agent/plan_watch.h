#pragma once
// Waiting for the plan this agent asked the planner for (docs/design.md, "Faults"): the plan
// that serves the request, a planner that restarted since the request was accepted (it knows
// nothing of it), a planner seen to be gone, the timeout, or the node stopping — whichever
// comes first. ROS-free: the node feeds it the plans it receives and tells it how to look for
// the planner; the re-plan follow-up (glocal_core/replan_retry.h) decides what to do next.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>

namespace glocal_agent {

class PlanWatch {
 public:
  enum class Outcome { Served, Stopping, PlannerRestarted, PlannerGone, TimedOut };

  // Every plan received: plan_id 0 is a planner's initial plan (it started or restarted), any
  // other serves the request of `requested_tick` and every earlier one.
  void planSeen(std::uint64_t plan_id, std::uint32_t requested_tick);
  // Planner starts seen so far; read before a request is sent and handed to requestAccepted.
  int plannerStarts() const;
  // The request sent when plannerStarts() was `starts_when_sent` was accepted.
  void requestAccepted(int starts_when_sent);
  // The node is shutting down: every wait returns.
  void stop();

  // Waits for the plan of the request of `tick`, at most `timeout_s` [s, wall]. Every
  // `probe_s` [s, wall] without news it calls `planner_up` (without its lock held): false means
  // the planner is gone, so the caller can ask again at once instead of waiting out the timeout.
  Outcome await(std::uint32_t tick, double timeout_s, double probe_s, const std::function<bool()>& planner_up);
  // A wall-clock pause of `seconds`; false when the watch was stopped meanwhile (or before).
  bool pause(double seconds);

 private:
  std::optional<Outcome> settled(std::uint32_t tick) const;  // under mutex_

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool stopping_ = false;
  long long served_request_tick_ = -1;  // the latest requested_tick a plan served
  int planner_starts_ = 0;
  int planner_starts_at_request_ = 0;
};

const char* name(PlanWatch::Outcome outcome);

}  // namespace glocal_agent
