#pragma once
// The planner's parameters from the parameter server (the namespace config/planner.yaml is
// loaded into, `planner/`): read by the planner node, and by agent nodes whose
// agent/replan_strategy is lookahead (they run the planner's GA to predict a re-plan). Header-only
// so that the ROS-free planner library stays free of roscpp.
#include <ros/node_handle.h>

#include <stdexcept>
#include <type_traits>

#include "glocal_planner/ga_params.h"
#include "glocal_ros/params.h"

namespace glocal_planner {

// Every key required, each checked (glocal_ros::ParamError naming the namespace, key and value).
inline GaParams loadGaParamsFromServer(const ros::NodeHandle& p) {
  GaParams ga;
  visitGaParams(ga, [&](const char* key, auto& member) {
    if constexpr (std::is_same_v<std::decay_t<decltype(member)>, std::uint64_t>) {
      (void)key;
      member = glocal_ros::requireSeed(p);  // "seed", >= 0
    } else {
      glocal_ros::readParam(p, key, member);
    }
  });
  try {
    validate(ga, "planner parameters");
  } catch (const std::invalid_argument& e) {
    throw glocal_ros::ParamError(p.getNamespace() + ": " + e.what());
  }
  return ga;
}

}  // namespace glocal_planner
