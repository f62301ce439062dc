#pragma once
// The environment as the requester of a re-plan whose requester died (docs/faults.md): the
// agent that held the planner lock may or may not have reached the planner before it died, so
// the environment asks (the planner answers a request it already has without computing twice)
// and follows it up as the agent would have (glocal_core/replan_retry.h). ROS-free: the request
// itself is the caller's (a service call in the node).
#include <cstdint>
#include <functional>

#include "glocal_core/replan_retry.h"
#include "glocal_environment/environment_session.h"

namespace glocal_environment {

class OrphanedReplan : public glocal::ReplanPort {
 public:
  // `request(tick)`: send the request; true when the planner accepted it.
  OrphanedReplan(EnvironmentSession& session, std::function<bool(std::uint32_t)> request)
      : session_(session), request_(std::move(request)) {}

  // Sees the re-plan of `tick` through; true when the mission had to be aborted (never served).
  bool follow(std::uint32_t tick, const glocal::ReplanRetryPolicy& policy);

  bool requestReplan(std::uint32_t tick) override;
  // Until the plan is in, the planner restarts (a respawned one knows nothing of the request),
  // or the timeout.
  bool awaitPlan(std::uint32_t tick, double timeout_s) override;
  bool pause(double seconds) override { return session_.pause(seconds); }

 private:
  EnvironmentSession& session_;
  std::function<bool(std::uint32_t)> request_;
  int starts_at_request_ = 0;
};

}  // namespace glocal_environment
