#pragma once
// Log throttling on wall time. rosconsole's *_THROTTLE macros measure ros::Time, which with
// use_sim_time stays 0 until the clock's first tick: before tick 0 (exactly when "waiting for"
// lines matter) they never print at all.
#include <ros/console.h>
#include <ros/time.h>

#include <string>

namespace glocal_ros {

class WallThrottle {
 public:
  explicit WallThrottle(double period_s) : period_(period_s) {}
  // True at the first call and then at most once per period.
  bool due() {
    const ros::WallTime now = ros::WallTime::now();
    if (!last_.isZero() && now - last_ < period_) return false;
    last_ = now;
    ++times_;
    return true;
  }
  // How many times due() said true: 1 after the first.
  int times() const { return times_; }

 private:
  ros::WallDuration period_;
  ros::WallTime last_;
  int times_ = 0;
};

// What a node still waits for before tick 0, now and then, so a run that never starts can be
// diagnosed: the first line is every normal start (INFO); one a throttle period later means the
// start is stuck (WARN).
inline void logNotReady(WallThrottle& throttle, const std::string& who, const std::string& missing) {
  if (!throttle.due()) return;
  if (throttle.times() == 1)
    ROS_INFO("%s: not ready yet, waiting for: %s", who.c_str(), missing.c_str());
  else
    ROS_WARN("%s: still not ready, waiting for: %s", who.c_str(), missing.c_str());
}

}  // namespace glocal_ros
