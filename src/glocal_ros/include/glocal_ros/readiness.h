#pragma once
// A node's readiness before tick 0: each round (a wall timer) lists what it still waits for, in
// order: its links first, then the services the master lists (asked only once the links are up:
// the master's whole state costs, ServiceCensus). What is missing is logged now and then
// (logNotReady): once as INFO, since every normal start waits a moment, then as WARN.
#include <string>
#include <utility>
#include <vector>

#include "glocal_ros/master_state.h"
#include "glocal_ros/wall_throttle.h"

namespace glocal_ros {

class Readiness {
 public:
  explicit Readiness(std::string who) : who_(std::move(who)) {}
  // A new round: nothing missing yet.
  void begin() { missing_.clear(); }
  void need(bool ok, const std::string& what) {
    if (!ok) missing_ += (missing_.empty() ? "" : ", ") + what;
  }
  void needServices(const ros::NodeHandle& nh, const std::vector<std::string>& services) {
    if (missing_.empty() && !census_.allRegistered(nh, services)) need(false, "services " + census_.missing());
  }
  bool anyMissing() const { return !missing_.empty(); }
  // True when nothing is missing; otherwise says what is (throttled).
  bool done() {
    if (missing_.empty()) return true;
    logNotReady(log_, who_, missing_);
    return false;
  }

 private:
  std::string who_, missing_;
  ServiceCensus census_;
  WallThrottle log_{10.0};
};

}  // namespace glocal_ros
