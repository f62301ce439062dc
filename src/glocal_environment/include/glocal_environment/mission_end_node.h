#pragma once
// The node that ends a benchmark launch (launch/benchmark.launch, required): it exits once the
// environment has published the mission's result. The environment itself cannot be the required
// node because roslaunch respawns it (docs/faults.md, "The environment respawns"), and a
// respawned node cannot be required.
//
// Stopped by a signal (Ctrl-C, roslaunch ending the launch), it waits kSignalGraceS before it
// exits: the environment, signalled at the same moment, asks the master whether mission_end is
// gone to tell "mission_end died" from "shut down", and must find it still there.
#include <glocal_msgs/MissionResult.h>
#include <ros/ros.h>

#include "glocal_ros/senders.h"

namespace glocal_environment {

class MissionEndNode {
 public:
  MissionEndNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private);
  static constexpr double kSignalGraceS = 1.0;
  // A latched result reaches a subscriber still connecting (rosbag, the viz) in this time [s].
  static constexpr double kResultGraceS = 0.1;

 private:
  void onResult(const ros::MessageEvent<const glocal_msgs::MissionResult>& event);
  void watchSignal(const ros::WallTimerEvent&);
  void endIn(double seconds);

  ros::NodeHandle nh_;
  glocal_ros::Senders senders_{nh_};
  ros::Subscriber result_sub_;
  ros::WallTimer signal_timer_, end_timer_;
};

}  // namespace glocal_environment
