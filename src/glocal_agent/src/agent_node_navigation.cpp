#include "glocal_agent/agent_node_navigation.h"

namespace glocal_agent {

namespace {
double wallNow() { return ros::WallTime::now().toSec(); }
}  // namespace

NavigationClient::NavigationClient(ros::NodeHandle& nh, const std::string& robot, glocal::Vec2 start, int goal_failures,
                                   double pose_timeout_s)
    : robot_(robot),
      action_(std::make_unique<Client>(nh, robot + "/move_base", /*spin_thread=*/true)),
      pose_(start),
      watch_(goal_failures, pose_timeout_s) {}

NavigationSample NavigationClient::sample() {
  bool cancel = false;
  NavigationSample out;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = wallNow();
    try {
      const geometry_msgs::TransformStamped t =
          tf_buffer_.lookupTransform("map", robot_ + "/base_footprint", ros::Time(0));
      pose_ = {t.transform.translation.x, t.transform.translation.y};
      watch_.pose(pose_, t.header.stamp.toSec(), now);
    } catch (const tf2::TransformException&) {
      // No pose yet (or none any more): the last one stands, and its age tells.
    }
    const bool was_failed = watch_.failed().has_value();
    if (watch_.check(goal_.has_value(), now) && !was_failed && goal_) {
      goal_.reset();
      cancel = true;  // a failed robot is driven no more
    }
    out = NavigationSample{pose_, reached_, failed_};
    failed_.reset();  // told once: a task given back to the robot later is tried again
  }
  if (cancel) action_->cancelGoal();  // actionlib is called with no lock of ours held
  return out;
}

void NavigationClient::pursue(const std::optional<glocal::Vec2>& goal) {
  move_base_msgs::MoveBaseGoal g;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (watch_.failed()) return;  // a failed robot is driven no more
    // Under way there, standing there already (working on site), or just failed there (the next
    // sample tells the route, which drops the task).
    if (goal && (samePlace(goal_, *goal) || (!goal_ && (samePlace(reached_, *goal) || samePlace(failed_, *goal)))))
      return;
    const bool had_goal = goal_.has_value();
    goal_ = goal;
    if (!goal) {
      if (!had_goal) return;
    } else {
      reached_.reset();
      failed_.reset();
      watch_.goalSent(wallNow());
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
  if (!samePlace(goal_, goal)) return;
  const bool reached = state == actionlib::SimpleClientGoalState::SUCCEEDED;
  goal_.reset();  // ended: nothing to cancel
  if (!reached && state != actionlib::SimpleClientGoalState::ABORTED &&
      state != actionlib::SimpleClientGoalState::REJECTED) {
    return;  // preempted, recalled or lost by someone else: the next tick sends it again
  }
  if (reached) {
    reached_ = goal;
  } else {
    failed_ = goal;
    last_failure_ = state.toString() + (state.getText().empty() ? "" : ": " + state.getText());
  }
  watch_.goalEnded(reached, last_failure_);
}

std::optional<std::string> NavigationClient::robotFailed() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!watch_.failed() || failure_told_) return std::nullopt;
  failure_told_ = true;
  return watch_.failed();
}

std::string NavigationClient::lastFailure() {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_failure_;
}

}  // namespace glocal_agent
