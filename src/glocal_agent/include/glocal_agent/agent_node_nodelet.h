#pragma once
// The agent as a nodelet (agent_node_nodelet.cpp): made by agents_node for each agent it hosts.
#include <nodelet/nodelet.h>

#include <boost/shared_ptr.hpp>
#include <memory>

#include "glocal_agent/world_keyframes.h"
#include "glocal_core/mission.h"
#include "glocal_ros/shared_timers.h"

namespace glocal_agent {

// An AgentNodelet on `mission`, read once for every agent of the process, on the process's
// shared timers (one roscpp timer per period for all its agents) and its keyframe decoder (one
// decoding of each keyframe for all its agents).
boost::shared_ptr<nodelet::Nodelet> makeAgentNodelet(std::shared_ptr<const glocal::Mission> mission,
                                                     std::shared_ptr<glocal_ros::SharedTimers> timers,
                                                     std::shared_ptr<KeyframeCache> keyframes);

}  // namespace glocal_agent
