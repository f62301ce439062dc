#pragma once
// The environment node's parameters, read once from the parameter server and validated
// (config/environment.yaml and config/system.yaml document them): the one place they are built.
#include <ros/node_handle.h>

#include <cstdint>
#include <string>

#include "glocal_core/mission.h"
#include "glocal_core/replan_retry.h"
#include "glocal_core/run_config.h"

namespace glocal_environment {

struct EnvironmentParams {
  glocal::RunConfig run;   // run-wide and environment/ parameters
  std::uint64_t seed = 1;  // run seed (failure injection, message loss)
  // agent/replan_*: the environment follows up a re-plan whose requester died, as it would have.
  glocal::ReplanRetryPolicy replan_retry;
  // environment/respawn, set by benchmark.launch where roslaunch respawns this node: it journals
  // (environment_node_journal.h), stays up after the end, and mission_end ends the launch. Not a
  // tuning parameter: false when unset (a node run on its own ends with the mission).
  bool respawn = false;
};

// Fails loudly (glocal_ros/params.h) on a missing or invalid key.
EnvironmentParams loadEnvironmentNodeParams(const ros::NodeHandle& nh, const glocal::Mission& mission);

// The line the environment starts its log with: the mission and the run.
std::string startLine(const glocal::Mission& mission, const EnvironmentParams& params);

}  // namespace glocal_environment
