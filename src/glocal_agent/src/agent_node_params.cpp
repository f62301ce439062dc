#include "glocal_agent/agent_node_params.h"

#include "glocal_planner/ga_params_node.h"
#include "glocal_planner/mission_planner.h"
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
  if (params.run.approach == glocal::Approach::Adaptive &&
      params.run.replan_strategy == glocal::ReplanStrategy::LookaheadLast) {
    readParam(nh, "environment/failures", params.run.failures);  // it is told how many will come
  }
  if (params.run.predictsThePlanner()) {
    const glocal_planner::GaParams ga = glocal_planner::runGaParams(
        glocal_planner::loadGaParamsFromServer(ros::NodeHandle(nh, "planner")), params.seed);
    try {
      params.lookahead = std::make_shared<const PlannerLookahead>(ga, params.run.strategy_lookahead_share,
                                                                  params.run.strategy_lookahead_seed);
    } catch (const std::invalid_argument& e) {
      throw ParamError(e.what());
    }
  }
  return params;
}

}  // namespace glocal_agent
