#pragma once
// Subscriptions whose links a failed negotiation left short are made anew
// (glocal_core/relink_rule.h, docs/design.md §10 "links before tick 0").
//
// One wall timer on the node handle's queue compares, every period, each watched subscription's
// publisher links with the publishers the master lists for its topic. The nodes watch their
// subscriptions until they start (from then on readiness has seen every link up, and a
// subscription made anew could miss a message); the planner watches its world_state for good.
#include <ros/ros.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "glocal_core/relink_rule.h"

namespace glocal_ros {

class LinkWatch {
 public:
  using Make = std::function<ros::Subscriber()>;
  // `owner` names the node in the log lines; `period_s` > 0 (system/relink_check_s).
  LinkWatch(ros::NodeHandle nh, double period_s, std::string owner);
  // Makes the subscription (sub = make()) and watches it: when it must be made anew, sub is
  // replaced by make(). `sub` must outlive this watch or its stop().
  void watch(ros::Subscriber& sub, Make make);
  // Watch no more (idempotent).
  void stop();
  // Subscriptions made anew so far.
  int relinked() const { return relinked_; }

 private:
  struct Watched {
    ros::Subscriber* sub;
    Make make;
    glocal::RelinkRule rule;
  };
  void check(const ros::WallTimerEvent&);
  ros::NodeHandle nh_;
  std::string owner_;
  std::vector<Watched> watched_;
  ros::WallTimer timer_;
  int relinked_ = 0;
};

}  // namespace glocal_ros
