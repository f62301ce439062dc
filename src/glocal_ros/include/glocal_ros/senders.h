#pragma once
// The trust boundary (docs/trust.md): a message or a service call about one node's part of the
// mission — an agent's state, its lock, its reply; the plan; the world state; a tick — is taken
// only from that node. ROS 1 names the sender of each message (MessageEvent::getPublisherName)
// and the caller of each service (ServiceEvent::getCallerName); this tells whether that name is
// the node of a role in this run. Refusals are logged at most once per interval and per kind.
#include <ros/ros.h>

#include <cmath>
#include <mutex>
#include <string>

#include "glocal_ros/wall_throttle.h"

namespace glocal_ros {

class Senders {
 public:
  explicit Senders(const ros::NodeHandle& nh) : nh_(nh) {}
  // `caller` is this run's node named `node` ("environment", "clock", "relay", "planner", an
  // observer): the name resolved in the namespace the run's nodes share.
  bool is(const std::string& caller, const std::string& node) const {
    return !node.empty() && node.find('/') == std::string::npos && caller == nh_.resolveName(node);
  }
  // `caller` is the node of mission agent `agent`: <agent>_node (launch/agent.launch).
  bool isAgent(const std::string& caller, const std::string& agent) const {
    return !agent.empty() && is(caller, agent + kAgentNodeSuffix);
  }
  static constexpr const char* kAgentNodeSuffix = "_node";

 private:
  ros::NodeHandle nh_;
};

// A number a message may carry: finite and within [lo, hi].
inline bool finiteIn(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace glocal_ros

// Log a refused input, at most every 5 wall seconds per call site (simulated time stands still
// before tick 0): a flood of forged messages must not flood the log too.
#define GLOCAL_REFUSED(...)                                                  \
  do {                                                                       \
    static std::mutex glocal_refused_mutex_;                                 \
    static glocal_ros::WallThrottle glocal_refused_throttle_{5.0};           \
    std::lock_guard<std::mutex> glocal_refused_lock_(glocal_refused_mutex_); \
    if (glocal_refused_throttle_.due()) ROS_WARN(__VA_ARGS__);               \
  } while (0)
