#pragma once
// The agent as a nodelet (agent_node_nodelet.cpp): made by agents_node for each agent it hosts.
#include <nodelet/nodelet.h>

#include <boost/shared_ptr.hpp>
#include <memory>

#include "glocal_agent/agent_node_update_cache.h"
#include "glocal_core/mission.h"
#include "glocal_ros/shared_timers.h"

namespace glocal_agent {

// An AgentNodelet on `mission`, read once for every agent of the process, on the process's
// shared timers (one roscpp timer per period for all its agents) and its world update cache (one
// decoding of each world update for all its agents).
boost::shared_ptr<nodelet::Nodelet> makeAgentNodelet(std::shared_ptr<const glocal::Mission> mission,
                                                     std::shared_ptr<glocal_ros::SharedTimers> timers,
                                                     std::shared_ptr<WorldUpdateCache> updates);

}  // namespace glocal_agent
