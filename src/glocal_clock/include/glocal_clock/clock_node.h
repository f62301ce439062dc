#pragma once
// ROS wrapper of the TickBarrier: publishes `tick` and ROS simulated time on /clock, listens to
// `tick_report` and to `plan` (it starts ticking once the initial plan is out and every
// participant is READY).
#include <glocal_msgs/Plan.h>
#include <glocal_msgs/TickReport.h>
#include <ros/ros.h>

#include <map>
#include <memory>
#include <set>
#include <string>

#include "glocal_clock/tick_barrier.h"
#include "glocal_ros/link_watch.h"
#include "glocal_ros/senders.h"

namespace glocal_clock {

struct ClockParams {
  double tick_s = 1.0;          // simulated seconds per tick [s], > 0
  // At most this many ticks per wall second; 0 = no limit. Lockstep: clock/max_rate_hz (for the
  // real-time re-plan model); wall time: time_scale / tick_s, a tick every tick_s of scaled wall time.
  double max_rate_hz = 0.0;
  bool wall = false;  // time: wall — negotiations do not hold a tick
};

class ClockNode {
 public:
  // Throws glocal_ros::ParamError / glocal::MissionError on bad configuration.
  ClockNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private);

 private:
  // Taken only from their senders (glocal_ros/senders.h): reports from their reporters (or the
  // environment's LEAVING for an agent that left), the plan from the planner.
  void onReport(const ros::MessageEvent<const glocal_msgs::TickReport>& event);
  void onPlan(const ros::MessageEvent<const glocal_msgs::Plan>& event);
  // A respawned clock: the environment's latched barrier state (TickBarrier::resume).
  void onTickState(const ros::MessageEvent<const glocal_msgs::TickReport>& event);
  void take(const glocal_msgs::TickReport& report);  // a report from its sender, to the barrier
  void maybeStart();
  void scheduleTick();
  void publishTick();

  ros::NodeHandle nh_;
  glocal_ros::Senders senders_{nh_};
  std::set<std::string> agents_;  // the mission's agents: they report from <agent>_node
  ClockParams params_;
  std::unique_ptr<TickBarrier> barrier_;
  ros::Publisher tick_pub_;
  ros::Publisher clock_pub_;
  ros::Subscriber report_sub_;
  ros::Subscriber plan_sub_;
  std::unique_ptr<glocal_ros::LinkWatch> link_watch_;  // until tick 0 (after the subscribers)
  ros::WallTimer rate_timer_;
  ros::WallTimer wait_log_timer_;
  ros::WallTime last_tick_wall_;
  bool plan_received_ = false;
  bool resuming_ = false;  // this clock respawned mid-mission
  ros::Subscriber tick_state_sub_;
  std::map<std::string, glocal_msgs::TickReport> held_;  // resuming: each reporter's latest report
  bool all_ready_ = false;
};

}  // namespace glocal_clock
