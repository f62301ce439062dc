#pragma once
// The agent node's parameters, read once from the parameter server and validated
// (config/agent.yaml documents them): the one place they are built.
#include <ros/node_handle.h>

#include <cstdint>
#include <memory>
#include <string>

#include "glocal_agent/planner_lookahead.h"
#include "glocal_core/mission.h"
#include "glocal_core/run_config.h"

namespace glocal_agent {

struct AgentParams {
  std::string agent;         // mission agent this node is (~agent)
  glocal::RunConfig run;     // every run and agent/ parameter, validated (the one copy)
  double disposition = 0.0;  // w_i(t) of this agent, in [-1, 1]
  std::uint64_t seed = 1;    // run seed (message loss draws, the first-replies model)
  // replan_strategy lookahead under approach adaptive: the planner's prediction, from the
  // planner's parameters (planner/) with the run seed; null otherwise.
  std::shared_ptr<const PlannerLookahead> lookahead;
};

// Fails loudly (glocal_ros/params.h) on a missing or invalid key, or an agent not in `mission`.
AgentParams loadAgentNodeParams(const ros::NodeHandle& nh, const ros::NodeHandle& nh_private,
                                const glocal::Mission& mission);

}  // namespace glocal_agent
