#include "glocal_clock/clock_node.h"

#include <glocal_msgs/Tick.h>
#include <rosgraph_msgs/Clock.h>

#include <algorithm>
#include <cmath>

#include "glocal_ros/params.h"

namespace glocal_clock {

namespace {
const char* kEnvironment = "environment";
}

ClockNode::ClockNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private) : nh_(nh) {
  (void)nh_private;  // the clock's keys are clock/<key> of the run namespace
  glocal::RunConfig c = glocal_ros::loadSystemParams(nh);
  glocal_ros::loadClockParams(nh, c);
  params_.tick_s = c.tick_s;
  params_.wall = c.time == glocal::TimeMode::Wall;
  params_.max_rate_hz = params_.wall ? c.time_scale / c.tick_s : c.max_rate_hz;
  const glocal::Mission mission = glocal_ros::loadMissionParam(nh);
  std::vector<std::string> agents;
  for (const auto& a : mission.agents) agents.push_back(a.name);
  agents_.insert(agents.begin(), agents.end());
  barrier_ =
      std::make_unique<TickBarrier>(kEnvironment, agents, c.clock_observers,
                                    params_.wall ? TickBarrier::Holds::LeaderOnly : TickBarrier::Holds::Negotiations);

  tick_pub_ = nh_.advertise<glocal_msgs::Tick>("tick", 1, /*latch=*/true);
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 1, /*latch=*/true);
  // Reports of every participant for one tick must all be kept: queue = participants * 4.
  // A READY lost with a link that never formed would hold tick 0 for good; made anew, the
  // subscription gets every participant's latched READY again (TickBarrier::ready is idempotent).
  link_watch_ = std::make_unique<glocal_ros::LinkWatch>(nh_, c.relink_check_s, "clock");
  const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
  const std::size_t queue = (agents.size() + 1) * 4;
  link_watch_->watch(report_sub_, [this, queue, fast] {
    return nh_.subscribe("tick_report", queue, &ClockNode::onReport, this, fast);
  });
  // A clock that respawned (the launch sets clock/started false, the first clock true once tick
  // 0 is out) takes up the current tick from the environment's latched tick_state and every
  // participant's latched report, instead of waiting for tick 0 again.
  nh_.getParam("clock/started", resuming_);
  if (resuming_) {
    link_watch_->subscribe(tick_state_sub_, nh_, "tick_state", 1, &ClockNode::onTickState, this,
                           [this] { return barrier_->started(); });
  }
  // Tick 0 waits for the latched plan 0: a link that is up but never brings it is made anew.
  link_watch_->watchLatched(
      plan_sub_, [this, fast] { return nh_.subscribe("plan", 4, &ClockNode::onPlan, this, fast); },
      [this] { return plan_received_; });
  // Until tick 0, say now and then whom the clock is waiting for (diagnosing a run that never starts).
  wait_log_timer_ = nh_.createWallTimer(ros::WallDuration(10.0), [this](const ros::WallTimerEvent&) {
    if (barrier_->started()) {
      wait_log_timer_.stop();
      return;
    }
    maybeStart();
  });
  rosgraph_msgs::Clock zero;
  if (!resuming_) clock_pub_.publish(zero);
  ROS_INFO(
      "clock: waiting for the initial plan, %zu participants and %zu observers (time %s, tick_s %.3f s, max rate %.1f "
      "Hz)",
      agents.size() + 1, c.clock_observers.size(), glocal::name(c.time), params_.tick_s, params_.max_rate_hz);
}

void ClockNode::onPlan(const ros::MessageEvent<const glocal_msgs::Plan>& event) {
  if (!senders_.is(event.getPublisherName(), "planner")) {
    GLOCAL_REFUSED("clock: refused a plan from %s", event.getPublisherName().c_str());
    return;
  }
  const glocal_msgs::Plan& plan = *event.getMessage();
  if (plan.plan_id != 0 || plan_received_) return;
  plan_received_ = true;
  maybeStart();
}

// A report is its reporter's own, or the environment's about an agent that left (it speaks for
// the dead and the hung): nobody else may move the barrier.
void ClockNode::onReport(const ros::MessageEvent<const glocal_msgs::TickReport>& event) {
  const glocal_msgs::TickReport& report = *event.getMessage();
  const std::string& from = event.getPublisherName();
  // Agents report from <agent>_node; the environment and observers under their node names.
  const bool own =
      agents_.count(report.reporter) ? senders_.isAgent(from, report.reporter) : senders_.is(from, report.reporter);
  const bool for_the_departed = senders_.is(from, kEnvironment) && report.kind == glocal_msgs::TickReport::LEAVING;
  if (!own && !for_the_departed) {
    GLOCAL_REFUSED("clock: refused a report of '%s' from %s", report.reporter.c_str(), from.c_str());
    return;
  }
  if (resuming_ && !barrier_->started()) {
    // Until tick_state says where the barrier was, keep each reporter's latest report.
    if (report.kind != glocal_msgs::TickReport::READY) held_[report.reporter] = report;
    return;
  }
  take(report);
}

void ClockNode::onTickState(const ros::MessageEvent<const glocal_msgs::TickReport>& event) {
  if (!senders_.is(event.getPublisherName(), kEnvironment)) {
    GLOCAL_REFUSED("clock: refused a tick_state from %s", event.getPublisherName().c_str());
    return;
  }
  if (barrier_->started()) return;  // resumed already: reports move the barrier from now on
  const glocal_msgs::TickReport& state = *event.getMessage();
  const bool complete = barrier_->resume(state.tick, state.awaited) == TickBarrier::Result::Complete;
  link_watch_->stop();
  ROS_WARN("clock: respawned; resuming at tick %u, which the environment closed (%zu agent(s) awaited)", state.tick,
           state.awaited.size());
  if (complete) scheduleTick();
  // The reports held meanwhile, oldest tick first: one of a later tick (the environment's, or an
  // agent's that came before the tick_state) counts once the barrier gets there.
  std::vector<glocal_msgs::TickReport> held;
  for (const auto& entry : held_) held.push_back(entry.second);
  held_.clear();
  std::stable_sort(held.begin(), held.end(), [](const auto& a, const auto& b) { return a.tick < b.tick; });
  for (const auto& report : held) take(report);
}

void ClockNode::take(const glocal_msgs::TickReport& report) {
  if (report.kind == glocal_msgs::TickReport::READY) {
    if (barrier_->ready(report.reporter) == TickBarrier::Result::Complete) {
      all_ready_ = true;
      maybeStart();
    }
    return;
  }
  const bool leaving = report.kind == glocal_msgs::TickReport::LEAVING;
  const bool before_start = !barrier_->started();
  if (barrier_->report(report.reporter, report.tick, leaving, report.awaited) != TickBarrier::Result::Complete) return;
  if (before_start) {
    all_ready_ = true;  // the one still missing left: everybody left is ready
    maybeStart();
  } else {
    scheduleTick();
  }
}

void ClockNode::maybeStart() {
  if (barrier_->started()) return;
  if (resuming_) {
    ROS_INFO("clock: respawned; waiting for the environment's tick_state (tick_state links: %u)",
             tick_state_sub_.getNumPublishers());
    return;
  }
  if (!plan_received_ || !all_ready_) {
    std::string waiting;
    for (const auto& p : barrier_->outstanding()) waiting += " " + p;
    ROS_INFO("clock: waiting for%s%s (tick_report links: %u)", plan_received_ ? "" : " the initial plan and", waiting.c_str(),
             report_sub_.getNumPublishers());
    return;
  }
  barrier_->start();
  link_watch_->stop();  // from tick 0 on a subscription made anew could miss a report
  ROS_INFO("clock: initial plan and all participants ready, tick 0");
  publishTick();
}

void ClockNode::scheduleTick() {
  if (params_.max_rate_hz <= 0) {
    publishTick();
    return;
  }
  // Real-time model and wall time: ticks come no faster than max_rate_hz, so wall time spent
  // planning (and, in wall time, negotiating) turns into ticks. A one-shot wall timer, never a
  // sleep in the callback.
  const ros::WallDuration period(1.0 / params_.max_rate_hz);
  const ros::WallDuration elapsed = ros::WallTime::now() - last_tick_wall_;
  if (elapsed >= period) {
    publishTick();
    return;
  }
  rate_timer_ = nh_.createWallTimer(period - elapsed, [this](const ros::WallTimerEvent&) { publishTick(); },
                                    /*oneshot=*/true);
}

void ClockNode::publishTick() {
  last_tick_wall_ = ros::WallTime::now();
  glocal_msgs::Tick tick;
  tick.tick = barrier_->currentTick();
  tick.sim_time_s = tick.tick * params_.tick_s;
  rosgraph_msgs::Clock clock;
  clock.clock = ros::Time(tick.sim_time_s);
  clock_pub_.publish(clock);
  tick_pub_.publish(tick);
  if (tick.tick == 0 && !resuming_) nh_.setParam("clock/started", true);  // for a clock that respawns
}

}  // namespace glocal_clock
