#pragma once
// Whether a robot driven by its navigation has failed (motion: navigation, docs/robots.md), from
// what its agent sees of it, without ROS: its tf poses (position and stamp) and its goals'
// outcomes. Three rules, each enough:
// - goal_failures goals in a row ended aborted or rejected (a success resets the count);
// - no pose with a new stamp for pose_timeout_s wall seconds (its tf froze), goal or not;
// - a goal under way and the pose not moved (1 cm) for pose_timeout_s (the robot stopped).
// The first verdict stands (failed() stays set). NavigationClient feeds it.
#include <optional>
#include <string>

#include "glocal_core/mission.h"

namespace glocal_agent {

class RobotWatch {
 public:
  RobotWatch(int goal_failures, double pose_timeout_s);

  // A tf pose of the robot, stamped `stamp_s`, seen at wall time `now_s`.
  void pose(const glocal::Vec2& at, double stamp_s, double now_s);
  // A goal was sent at `now_s`: the robot's standing still counts from now.
  void goalSent(double now_s);
  // A goal ended: reached, or failed (aborted or rejected) with the action's words.
  void goalEnded(bool reached, const std::string& why);
  // At `now_s`, with a goal under way or not: why the robot failed, if it has (from then on).
  const std::optional<std::string>& check(bool driving, double now_s);
  const std::optional<std::string>& failed() const { return failed_; }

 private:
  void fail(const std::string& why);

  int goal_failures_;
  double pose_timeout_s_;
  std::optional<double> stamp_s_;         // the latest pose's stamp; none before the first pose
  double stamp_seen_s_ = 0.0;             // [wall s] when a new stamp came
  std::optional<glocal::Vec2> moved_to_;  // where the pose was when it last moved
  double moved_s_ = 0.0;                  // [wall s] when it last moved, or a goal was sent
  int failures_in_a_row_ = 0;
  std::optional<std::string> failed_;
};

}  // namespace glocal_agent
