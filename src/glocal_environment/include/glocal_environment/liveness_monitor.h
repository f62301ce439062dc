#pragma once
// Telling a dead agent from a hung one (docs/faults.md), without ROS: every agent subscribes to
// its liveness link, which drops when its process dies (a crash), and sends heartbeats from its
// main spinner, which stop when it hangs. The node feeds in the heartbeats and, at each check,
// which links are up; the monitor says who failed and why. Thread-safe.
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

#include "glocal_environment/mission_result.h"

namespace glocal_environment {

class LivenessMonitor {
 public:
  struct Verdict {
    int agent = -1;
    FailureCause cause = FailureCause::Crash;
    std::string why;
  };

  // `timeout_s`: silence that makes a hang (environment/agent_timeout_s).
  LivenessMonitor(std::size_t agents, double timeout_s, double now_s);

  void heartbeat(int agent, double now_s);
  // The start: every agent's silence counts from now.
  void restart(double now_s);
  // One check. `linked[a]`: a's liveness link is up now; `out[a]`: a is out of the mission
  // already (not judged). Before the start (`judging` false) only the links are recorded. A
  // crash is a link seen down at kDropChecks checks in a row after it was up: at the end of a
  // launch every process gets its signal at about the same time, and the environment's own
  // shutdown must win that race (an agent stopped by roslaunch is not a crash).
  std::vector<Verdict> check(const std::vector<bool>& linked, const std::vector<bool>& out, bool judging, double now_s);
  // Agents whose link has never been seen up (a crash of one could only be found as a hang),
  // less those out of the mission (`out[a]`; none when empty: a dead process never links).
  std::vector<int> neverLinked(const std::vector<bool>& out = {}) const;

 private:
  mutable std::mutex mutex_;
  double timeout_s_;
  static constexpr int kDropChecks = 2;
  std::vector<bool> was_linked_;
  std::vector<int> down_checks_;  // checks in a row with the link down, after it was up
  std::vector<double> last_heartbeat_s_;
};

}  // namespace glocal_environment
