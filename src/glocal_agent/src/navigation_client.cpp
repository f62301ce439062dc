#include "glocal_agent/navigation_client.h"

#include <cmath>

#include "glocal_core/number_format.h"

namespace glocal_agent {

namespace {
double wallNow() { return ros::WallTime::now().toSec(); }
}  // namespace

NavigationClient::NavigationClient(ros::NodeHandle& nh, const std::string& robot, glocal::Vec2 start, int goal_failures,
                                   double pose_timeout_s)
    : robot_(robot),
      goal_failures_(goal_failures),
      pose_timeout_s_(pose_timeout_s),
      action_(std::make_unique<Client>(nh, robot + "/move_base", /*spin_thread=*/true)),
      pose_(start),
      moved_to_(start),
      pose_seen_wall_(wallNow()) {}

NavigationSample NavigationClient::sample() {
  bool cancel = false;
  NavigationSample out;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      const geometry_msgs::TransformStamped t =
          tf_buffer_.lookupTransform("map", robot_ + "/base_footprint", ros::Time(0));
      if (!posed_ || t.header.stamp != stamp_) {
        posed_ = true;
        stamp_ = t.header.stamp;
        stamp_seen_wall_ = wallNow();
      }
      const glocal::Vec2 now{t.transform.translation.x, t.transform.translation.y};
      // A pose that moves is a robot that drives: one whose tf froze, or that stopped, does not.
      constexpr double kMoved = 0.01;  // [m]
      if (std::hypot(now.x - moved_to_.x, now.y - moved_to_.y) > kMoved) {
        moved_to_ = now;
        pose_seen_wall_ = wallNow();
      }
      pose_ = now;
    } catch (const tf2::TransformException&) {
      // No pose yet (or none any more): the last one stands, and its age tells.
    }
    const std::string timeout = glocal::shortestDouble(pose_timeout_s_) + " s";
    if (posed_ && wallNow() - stamp_seen_wall_ > pose_timeout_s_) {
      cancel = fail("its tf pose has not been updated for " + timeout);
    } else if (goal_ && wallNow() - pose_seen_wall_ > pose_timeout_s_) {
      cancel = fail("it has not moved for " + timeout + " while it had a goal");
    }
    out = NavigationSample{pose_, reached_, failed_};
  }
  if (cancel) action_->cancelGoal();  // actionlib is called with no lock of ours held
  return out;
}

void NavigationClient::pursue(const std::optional<glocal::Vec2>& goal) {
  auto near = [](const std::optional<glocal::Vec2>& a, const glocal::Vec2& b) {
    return a && std::hypot(a->x - b.x, a->y - b.y) <= 1e-6;
  };
  move_base_msgs::MoveBaseGoal g;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (robot_failed_) return;  // a failed robot is driven no more
    // Under way there, or standing there already (working on site).
    if (goal && (near(goal_, *goal) || (!goal_ && near(reached_, *goal)))) return;
    const bool had_goal = goal_.has_value();
    goal_ = goal;
    if (!goal) {
      if (!had_goal) return;
    } else {
      reached_.reset();
      failed_.reset();
      pose_seen_wall_ = wallNow();  // the pose's age counts from the goal on
      g.target_pose.header.frame_id = "map";
      g.target_pose.header.stamp = ros::Time::now();
      g.target_pose.pose.position.x = goal->x;
      g.target_pose.pose.position.y = goal->y;
      g.target_pose.pose.orientation.w = 1.0;
    }
  }
  if (!goal) {
    action_->cancelGoal();  // the route has nothing for it now (a re-plan is pending)
    return;
  }
  const glocal::Vec2 to = *goal;
  // A new goal preempts the robot's current one on its action server (move_base's rule).
  action_->sendGoal(g, [this, to](const actionlib::SimpleClientGoalState& state, const auto&) { onDone(to, state); });
}

void NavigationClient::onDone(const glocal::Vec2& goal, const actionlib::SimpleClientGoalState& state) {
  std::lock_guard<std::mutex> lock(mutex_);
  // A goal preempted or recalled was replaced or cancelled by this agent: nothing to tell.
  if (!goal_ || std::hypot(goal.x - goal_->x, goal.y - goal_->y) > 1e-6) return;
  if (state == actionlib::SimpleClientGoalState::SUCCEEDED) {
    reached_ = goal;
    failures_in_a_row_ = 0;
  } else if (state == actionlib::SimpleClientGoalState::ABORTED ||
             state == actionlib::SimpleClientGoalState::REJECTED) {
    failed_ = goal;
    last_failure_ = state.toString() + (state.getText().empty() ? "" : ": " + state.getText());
    goal_.reset();  // ended: nothing to cancel
    if (++failures_in_a_row_ >= goal_failures_) {
      fail(std::to_string(failures_in_a_row_) + " goals in a row failed (the last " + last_failure_ + ")");
    }
    return;
  } else {
    return;
  }
  goal_.reset();
}

bool NavigationClient::fail(const std::string& why) {
  if (robot_failed_) return false;
  robot_failed_ = why;
  const bool driving = goal_.has_value();
  goal_.reset();
  return driving;
}

std::optional<std::string> NavigationClient::robotFailed() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!robot_failed_ || failure_told_) return std::nullopt;
  failure_told_ = true;
  return robot_failed_;
}

std::string NavigationClient::lastFailure() {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_failure_;
}

}  // namespace glocal_agent
