#pragma once
// The node that ends a benchmark launch (launch/benchmark.launch, required): it exits once the
// environment has published the mission's result. The environment itself cannot be the required
// node because roslaunch respawns it (docs/faults.md, "The environment respawns"), and a
// respawned node cannot be required.
#include <glocal_msgs/MissionResult.h>
#include <ros/ros.h>

#include "glocal_ros/senders.h"

namespace glocal_environment {

class MissionEndNode {
 public:
  MissionEndNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private);

 private:
  void onResult(const ros::MessageEvent<const glocal_msgs::MissionResult>& event);

  ros::NodeHandle nh_;
  glocal_ros::Senders senders_{nh_};
  ros::Subscriber result_sub_;
};

}  // namespace glocal_environment
