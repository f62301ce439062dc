#pragma once
// The agent as a nodelet (agent_node_nodelet.cpp): made by agents_node for each agent it hosts.
#include <nodelet/nodelet.h>

#include <boost/shared_ptr.hpp>
#include <memory>

#include "glocal_core/mission.h"

namespace glocal_agent {

// An AgentNodelet on `mission`, read once for every agent of the process.
boost::shared_ptr<nodelet::Nodelet> makeAgentNodelet(std::shared_ptr<const glocal::Mission> mission);

}  // namespace glocal_agent
