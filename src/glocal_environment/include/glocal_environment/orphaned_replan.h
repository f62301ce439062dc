#pragma once
// The environment as the requester of a re-plan whose requester died (docs/faults.md): the
// agent that held the planner lock may or may not have reached the planner before it died, so
// the environment asks (the planner answers a request it already has without computing twice)
// and follows it up as the agent would have (glocal_core/replan_retry.h). ROS-free: the request
// itself is the caller's (a service call in the node).
#include <cstdint>
#include <functional>
#include <thread>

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

// Follows orphaned re-plans up on a thread of its own, one at a time (the planner lock is one),
// so the thread that found the requester dead goes on. `aborted()` is called when one had to
// abort the mission. The destructor waits for the one under way (EnvironmentSession::stop() ends
// its waits first).
class OrphanedReplanFollower {
 public:
  OrphanedReplanFollower(EnvironmentSession& session, std::function<bool(std::uint32_t)> request,
                         std::function<void()> aborted)
      : session_(session), request_(std::move(request)), aborted_(std::move(aborted)) {}
  OrphanedReplanFollower(const OrphanedReplanFollower&) = delete;
  OrphanedReplanFollower& operator=(const OrphanedReplanFollower&) = delete;
  ~OrphanedReplanFollower() { join(); }
  void follow(std::uint32_t tick, const glocal::ReplanRetryPolicy& policy);
  void join() {
    if (thread_.joinable()) thread_.join();
  }

 private:
  EnvironmentSession& session_;
  std::function<bool(std::uint32_t)> request_;
  std::function<void()> aborted_;
  std::thread thread_;
};

}  // namespace glocal_environment
