#pragma once
// The main() of every node: ros::init, the wider XML-RPC backlog (xmlrpc_backlog.h), the node
// object, ros::spin. A bad parameter or mission (an exception from the node's constructor or its
// callbacks) is logged as FATAL with the node's name and exits kBadInputExit; otherwise the
// node's exitCode() when it has one, else 0. A node with onShutdown() has it called once the
// spinner stopped (a shutdown of its own, or a signal), before it is destroyed; one with
// onSignal() has it called on SIGINT or SIGTERM instead of roscpp's handler, while ROS still
// runs, and the spinner is stopped after it.
#include <ros/ros.h>

#include <atomic>
#include <csignal>
#include <exception>
#include <memory>
#include <string>
#include <type_traits>

#include "glocal_ros/params.h"
#include "glocal_ros/xmlrpc_backlog.h"

namespace glocal_ros {

template <class Node, class = void>
struct HasExitCode : std::false_type {};
template <class Node>
struct HasExitCode<Node, std::void_t<decltype(std::declval<const Node&>().exitCode())>> : std::true_type {};

// SIGINT (and SIGTERM), seen by a node that handles them itself (one with onSignal()): a signal
// handler can reach only static storage, so the flag is this function's; the node polls it.
inline std::atomic<bool>& signalled() {
  static std::atomic<bool> flag{false};
  return flag;
}
inline void noteSignal(int) { signalled() = true; }

template <class Node, class = void>
struct HasOnSignal : std::false_type {};
template <class Node>
struct HasOnSignal<Node, std::void_t<decltype(std::declval<Node&>().onSignal())>> : std::true_type {};

template <class Node, class = void>
struct HasOnShutdown : std::false_type {};
template <class Node>
struct HasOnShutdown<Node, std::void_t<decltype(std::declval<Node&>().onShutdown())>> : std::true_type {};

// `on_start_failure`, when given, is told the error of a node that could not be made (after the
// FATAL line, before the exit).
template <class Node>
int runNode(int argc, char** argv, const char* default_name, void (*on_start_failure)(const std::string&) = nullptr) {
  // A node with onSignal() is told of SIGINT/SIGTERM while ROS still runs (it may still ask the
  // master who else is gone, and must call ros::shutdown itself); the others get roscpp's handler.
  if constexpr (HasOnSignal<Node>::value) {
    ros::init(argc, argv, default_name, ros::init_options::NoSigintHandler);
    std::signal(SIGINT, noteSignal);
    std::signal(SIGTERM, noteSignal);
  } else {
    ros::init(argc, argv, default_name);
  }
  ros::NodeHandle nh, nh_private("~");
  widenXmlRpcBacklog();  // before any peer knows this node: no 1 s retries at start-up
  std::unique_ptr<Node> made;
  try {
    made = std::make_unique<Node>(nh, nh_private);
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), e.what());
    if (on_start_failure) on_start_failure(e.what());
    return kBadInputExit;
  }
  try {
    Node& node = *made;
    ros::WallTimer signal_watch;  // a signal handler may only set a flag: polled on the spinner
    if constexpr (HasOnSignal<Node>::value) {
      signal_watch = nh.createWallTimer(ros::WallDuration(0.02), [&node, &signal_watch](const ros::WallTimerEvent&) {
        if (!signalled()) return;
        signal_watch.stop();
        node.onSignal();
        ros::shutdown();
      });
    }
    ros::spin();
    if constexpr (HasOnShutdown<Node>::value) node.onShutdown();
    if constexpr (HasExitCode<Node>::value) return node.exitCode();
    return 0;
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), e.what());
    return kBadInputExit;
  }
}

}  // namespace glocal_ros
