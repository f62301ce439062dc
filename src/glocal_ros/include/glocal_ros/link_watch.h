#pragma once
// Links of a subscription that a failed negotiation left missing are negotiated again
// (glocal_core/relink_rule.h, docs/design.md §10 "links before tick 0").
//
// One wall timer on the node handle's queue compares, every period, each watched subscription's
// publisher links with the publishers the master lists for its topic; short in two checks in a
// row, the subscription negotiates again with exactly the publishers it has no link to and no
// negotiation under way with. Links to the publishers the master listed are left alone (roscpp
// drops a link whose publisher is missing from the list: one that registered within the few
// milliseconds between the master's answer and the update loses its link, and gets it back two
// checks later). The nodes watch their subscriptions until they start, the relay until it has
// every agent; the planner watches its world_state for good.
#include <ros/ros.h>

#include <cstdint>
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
  // Makes the subscription (sub = make()) and watches it. `sub` must outlive this watch or its
  // stop().
  void watch(ros::Subscriber& sub, Make make);
  // The same, for a subscription that waits for a latched message: once `received` says it is
  // in, only its links are watched; until then a subscription whose links are all up but whose
  // message has not come in three checks in a row is made anew (glocal::LatchedRule). A null
  // `received` is watch().
  void watchLatched(ros::Subscriber& sub, Make make, std::function<bool()> received);
  // watch() of nh.subscribe(topic, queue, callback, obj) over TCP_NODELAY (the protocol's small
  // messages go out at once), for a member-function callback.
  // With `received`, watchLatched().
  template <class M, class T>
  void subscribe(ros::Subscriber& sub, ros::NodeHandle nh, const std::string& topic, std::uint32_t queue,
                 void (T::*callback)(M), T* obj, std::function<bool()> received = nullptr) {
    watchLatched(
        sub,
        [nh, topic, queue, callback, obj]() mutable {
          return nh.subscribe(topic, queue, callback, obj, ros::TransportHints().tcpNoDelay());
        },
        std::move(received));
  }
  // Watch no more (idempotent).
  void stop();

 private:
  struct Watched {
    ros::Subscriber* sub;
    glocal::RelinkRule rule;
    Make make;
    std::function<bool()> received;  // empty: no latched message awaited
    glocal::LatchedRule latched;
  };
  void check(const ros::WallTimerEvent&);
  ros::NodeHandle nh_;
  std::string owner_;
  std::vector<Watched> watched_;
  ros::WallTimer timer_;
};

}  // namespace glocal_ros
