#include "glocal_environment/environment_node_params.h"

#include "glocal_ros/params.h"

namespace glocal_environment {

EnvironmentParams loadEnvironmentNodeParams(const ros::NodeHandle& nh, const glocal::Mission& mission) {
  EnvironmentParams params;
  params.run = glocal_ros::loadSystemParams(nh);
  params.seed = glocal_ros::requireSeed(nh);
  glocal_ros::loadEnvironmentParams(nh, params.run, mission.agents.size());  // environment/<key>
  glocal::RunConfig agent = params.run;
  glocal_ros::loadAgentParams(nh, agent, mission.agentNames());
  params.replan_retry = glocal::ReplanRetryPolicy::of(agent);
  nh.getParam("environment/respawn", params.respawn);
  return params;
}

std::string startLine(const glocal::Mission& mission, const EnvironmentParams& params) {
  return "mission " + mission.name + ", " + std::to_string(mission.agents.size()) + " agents, " +
         std::to_string(mission.tasks.size()) + " tasks, approach " + glocal::name(params.run.approach) + ", " +
         std::to_string(params.run.failures) + " failures, seed " + std::to_string(params.seed);
}

}  // namespace glocal_environment
