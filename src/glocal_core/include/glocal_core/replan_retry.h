#pragma once
// Seeing a global re-plan through when the planner may crash (docs/faults.md: the holder of
// the planner lock — an agent, or the environment for a holder that died — waits for the plan
// it asked for; when the request failed, or the planner is gone, or no plan came within the
// timeout, it asks again, at most `retries` more times, pausing `first_pause_s` and then twice
// as long each time, so a respawning planner can come up. ROS-free: the caller's port does the
// talking and the waiting.
#include <cstdint>

#include "glocal_core/run_config.h"

namespace glocal {

class ReplanPort {
 public:
  virtual ~ReplanPort() = default;
  // Send the re-plan request of tick `tick`; false when refused or the planner is unreachable.
  virtual bool requestReplan(std::uint32_t tick) = 0;
  // Wait until the plan answering the request of `tick` is in (true), or the planner is seen to
  // be gone, or `timeout_s` wall seconds have passed (false).
  virtual bool awaitPlan(std::uint32_t tick, double timeout_s) = 0;
  // Wall-clock pause before a retry; false when the caller is shutting down (give up quietly).
  virtual bool pause(double seconds) = 0;
};

struct ReplanRetryPolicy {
  int retries = 5;             // requests after the first
  double first_pause_s = 1.0;  // [s, wall], doubling
  double timeout_s = 60.0;     // [s, wall] wait for one request's plan

  // agent/replan_retries, replan_retry_s, replan_timeout_s.
  static ReplanRetryPolicy of(const RunConfig& c) { return ReplanRetryPolicy{c.replan_retries, c.replan_retry_s, c.replan_timeout_s}; }
};

struct ReplanFollowUp {
  bool served = false;  // the plan came
  int requests = 0;     // requests sent here (the first one not counted when already sent)
};

// `requested`: the first request was already sent and accepted.
ReplanFollowUp followReplan(ReplanPort& port, std::uint32_t tick, bool requested, const ReplanRetryPolicy& policy);

}  // namespace glocal
