// `agents_node`: one process that hosts agents agent_<first> .. agent_<first + count - 1> as
// nodelets (docs/scale.md, "Agents as nodelets"), each under the name its own node would have
// (<agent>_node: its private parameters, logs and services are where they would be). The
// nodelets are made here, not looked up through pluginlib, so the process needs no plugin
// registry; a stock nodelet manager can load the same class (glocal_agent/AgentNodelet).
//   ~first (int, default 0), ~count (int, > 0): the agents it hosts
//   ~num_worker_threads (int, default 0 = one per core): threads that run the agents' callbacks
#include <nodelet/loader.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <boost/function.hpp>
#include <exception>
#include <memory>
#include <string>

#include "glocal_agent/agent_node_nodelet.h"
#include "glocal_core/mission.h"

#include "glocal_ros/params.h"
#include "glocal_ros/shared_timers.h"
#include "glocal_ros/xmlrpc_backlog.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "agents");
  ros::NodeHandle nh, nh_private("~");
  glocal_ros::widenXmlRpcBacklog();
  int first = 0, count = 0;
  nh_private.param("first", first, 0);
  if (!nh_private.getParam("count", count) || count <= 0 || first < 0) {
    ROS_FATAL("%s: ~count must be a number of agents > 0 and ~first >= 0 (got count %d, first %d)",
              ros::this_node::getName().c_str(), count, first);
    return glocal_ros::kBadInputExit;
  }
  // The mission is read once, for every agent (each would parse the whole file again).
  std::shared_ptr<const glocal::Mission> mission;
  try {
    mission = std::make_shared<const glocal::Mission>(glocal_ros::loadMissionParam(nh));
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), e.what());
    return glocal_ros::kBadInputExit;
  }
  // One roscpp timer per period for all the agents (glocal_ros/shared_timers.h), on this thread.
  auto timers = std::make_shared<glocal_ros::SharedTimers>(nh);
  // One decoding of each world update for all the agents (glocal_agent/agent_node_update_cache.h).
  auto updates = std::make_shared<glocal_agent::WorldUpdateCache>();
  const boost::function<boost::shared_ptr<nodelet::Nodelet>(const std::string&)> make = [mission, timers,
                                                                                         updates](const std::string&) {
    return glocal_agent::makeAgentNodelet(mission, timers, updates);
  };
  nodelet::Loader loader(make);
  for (int i = first; i < first + count; ++i) {
    const std::string agent = "agent_" + std::to_string(i);
    nh.setParam(agent + "_node/agent", agent);
    // A nodelet whose agent could not start (a bad parameter: FATAL) shut the process down.
    if (!loader.load(agent + "_node", "glocal_agent/AgentNodelet", ros::M_string(), nodelet::V_string()) ||
        !ros::ok()) {
      ROS_FATAL("%s: could not load %s", ros::this_node::getName().c_str(), agent.c_str());
      return glocal_ros::kBadInputExit;
    }
  }
  ROS_INFO("%s: hosting %d agents as nodelets", ros::this_node::getName().c_str(), count);
  ros::spin();
  return 0;
}
