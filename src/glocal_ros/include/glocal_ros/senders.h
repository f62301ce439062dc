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
  // Agents run as nodelets (docs/scale.md, "Agents as nodelets") share one process, and ROS 1
  // names the sender of their messages after it: the run-wide parameter `agents_manager` names
  // that node ("" or unset: every agent has a node of its own).
  explicit Senders(const ros::NodeHandle& nh) : nh_(nh) {
    std::string manager;
    if (nh_.getParam("agents_manager", manager) && !manager.empty() && manager.find('/') == std::string::npos) {
      manager_ = nh_.resolveName(manager);
    }
  }
  // `caller` is this run's node named `node` ("environment", "clock", "relay", "planner", an
  // observer): the name resolved in the namespace the run's nodes share.
  bool is(const std::string& caller, const std::string& node) const {
    return !node.empty() && node.find('/') == std::string::npos && caller == nh_.resolveName(node);
  }
  // `caller` is the node of mission agent `agent`: <agent>_node (launch/agent.launch), or, when
  // the agents run as nodelets, their process and nothing else (no node registers <agent>_node
  // then, so a stray one of that name would otherwise pass). Inside that process the agents
  // cannot be told apart by sender: a nodelet speaks for its own agent by the code it runs.
  bool isAgent(const std::string& caller, const std::string& agent) const {
    if (agent.empty()) return false;
    return manager_.empty() ? is(caller, agent + kAgentNodeSuffix) : caller == manager_;
  }
  // The nodes `live` agents run in, for counting links before tick 0: one per agent, or their
  // one nodelet process (it links each topic once, for every agent in it).
  std::size_t agentNodes(std::size_t live) const { return manager_.empty() ? live : (live > 0 ? 1 : 0); }
  // The agents run in one process (all of them: benchmark.launch nodelets:=true).
  bool agentsShareAProcess() const { return !manager_.empty(); }
  static constexpr const char* kAgentNodeSuffix = "_node";

 private:
  ros::NodeHandle nh_;
  std::string manager_;  // resolved name of the agents' nodelet manager, "" for none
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
