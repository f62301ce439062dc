#include "glocal_agent/robot_watch.h"

#include <cmath>

#include "glocal_core/number_format.h"

namespace glocal_agent {

RobotWatch::RobotWatch(int goal_failures, double pose_timeout_s)
    : goal_failures_(goal_failures), pose_timeout_s_(pose_timeout_s) {}

void RobotWatch::pose(const glocal::Vec2& at, double stamp_s, double now_s) {
  if (!stamp_s_ || stamp_s != *stamp_s_) {
    stamp_s_ = stamp_s;
    stamp_seen_s_ = now_s;
  }
  constexpr double kMoved = 0.01;  // [m]: jitter below this is no move
  if (!moved_to_ || std::hypot(at.x - moved_to_->x, at.y - moved_to_->y) > kMoved) {
    moved_to_ = at;
    moved_s_ = now_s;
  }
}

void RobotWatch::goalSent(double now_s) { moved_s_ = now_s; }

void RobotWatch::goalEnded(bool reached, const std::string& why) {
  if (reached) {
    failures_in_a_row_ = 0;
    return;
  }
  if (++failures_in_a_row_ >= goal_failures_) {
    fail(std::to_string(failures_in_a_row_) + " goals in a row failed (the last " + why + ")");
  }
}

const std::optional<std::string>& RobotWatch::check(bool driving, double now_s) {
  const std::string timeout = glocal::shortestDouble(pose_timeout_s_) + " s";
  if (stamp_s_ && now_s - stamp_seen_s_ > pose_timeout_s_) {
    fail("its tf pose has not been updated for " + timeout);
  } else if (driving && now_s - moved_s_ > pose_timeout_s_) {
    fail("it has not moved for " + timeout + " while it had a goal");
  }
  return failed_;
}

void RobotWatch::fail(const std::string& why) {
  if (!failed_) failed_ = why;
}

}  // namespace glocal_agent
