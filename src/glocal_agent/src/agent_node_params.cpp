#include "glocal_agent/agent_node_params.h"

#include "glocal_ros/params.h"

namespace glocal_agent {

AgentParams loadAgentNodeParams(const ros::NodeHandle& nh, const ros::NodeHandle& nh_private,
                                const glocal::Mission& mission) {
  using namespace glocal_ros;
  AgentParams params;
  params.agent = requireString(nh_private, "agent");
  if (mission.agentIndex(params.agent) < 0)
    badParam(nh_private, "agent", params.agent, "not an agent of mission '" + mission.name + "'");
  params.run = loadSystemParams(nh);
  // Shared by all agents (namespace agent/), so one overlay key retunes the whole team;
  // agent/willingness_by_agent/<name> sets w_i(t) of one agent.
  loadAgentParams(nh, params.run, mission.agentNames());
  params.disposition = params.run.dispositionOf(params.agent);
  params.seed = requireSeed(nh);
  return params;
}

}  // namespace glocal_agent
