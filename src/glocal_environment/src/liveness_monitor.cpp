#include "glocal_environment/liveness_monitor.h"

#include <cstdio>

namespace glocal_environment {

LivenessMonitor::LivenessMonitor(std::size_t agents, double timeout_s, double now_s)
    : timeout_s_(timeout_s), was_linked_(agents, false), down_checks_(agents, 0), last_heartbeat_s_(agents, now_s) {}

void LivenessMonitor::heartbeat(int agent, double now_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (agent >= 0 && static_cast<std::size_t>(agent) < last_heartbeat_s_.size()) last_heartbeat_s_[agent] = now_s;
}

void LivenessMonitor::restart(double now_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (double& t : last_heartbeat_s_) t = now_s;
}

std::vector<LivenessMonitor::Verdict> LivenessMonitor::check(const std::vector<bool>& linked,
                                                             const std::vector<bool>& out, bool judging, double now_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Verdict> failed;
  for (std::size_t a = 0; a < was_linked_.size(); ++a) {
    if (out[a]) continue;
    const bool was_linked = was_linked_[a];
    was_linked_[a] = was_linked || linked[a];
    down_checks_[a] = was_linked && !linked[a] ? down_checks_[a] + 1 : 0;
    if (!judging) continue;  // before the start nobody is judged: the launch is still coming up
    const double silent = now_s - last_heartbeat_s_[a];
    if (down_checks_[a] >= kDropChecks) {
      failed.push_back({static_cast<int>(a), FailureCause::Crash, "its connection dropped"});
    } else if (silent > timeout_s_) {
      char text[96];
      std::snprintf(text, sizeof text, "no heartbeat for %.1f s", silent);
      failed.push_back({static_cast<int>(a), FailureCause::Hang, text});
    }
  }
  return failed;
}

std::vector<int> LivenessMonitor::neverLinked(const std::vector<bool>& out) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<int> never;
  for (std::size_t a = 0; a < was_linked_.size(); ++a) {
    if (!was_linked_[a] && !(a < out.size() && out[a])) never.push_back(static_cast<int>(a));
  }
  return never;
}

}  // namespace glocal_environment
