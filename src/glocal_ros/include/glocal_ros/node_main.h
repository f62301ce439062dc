#pragma once
// The main() of every node: ros::init, the wider XML-RPC backlog (xmlrpc_backlog.h), the node
// object, ros::spin. A bad parameter or mission (an exception from the node's constructor or its
// callbacks) is logged as FATAL with the node's name and exits kBadInputExit; otherwise the
// node's exitCode() when it has one, else 0.
#include <ros/ros.h>

#include <exception>
#include <type_traits>

#include "glocal_ros/params.h"
#include "glocal_ros/xmlrpc_backlog.h"

namespace glocal_ros {

template <class Node, class = void>
struct HasExitCode : std::false_type {};
template <class Node>
struct HasExitCode<Node, std::void_t<decltype(std::declval<const Node&>().exitCode())>> : std::true_type {};

template <class Node>
int runNode(int argc, char** argv, const char* default_name) {
  ros::init(argc, argv, default_name);
  ros::NodeHandle nh, nh_private("~");
  widenXmlRpcBacklog();  // before any peer knows this node: no 1 s retries at start-up
  try {
    Node node(nh, nh_private);
    ros::spin();
    if constexpr (HasExitCode<Node>::value) return node.exitCode();
    return 0;
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), e.what());
    return kBadInputExit;
  }
}

}  // namespace glocal_ros
