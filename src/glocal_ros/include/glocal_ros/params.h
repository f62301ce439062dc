#pragma once
// Required ROS parameters: a missing or wrongly typed one throws ParamError naming the fully
// resolved parameter, so every node fails loudly at start-up instead of running on defaults.
#include <ros/node_handle.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "glocal_core/mission.h"
#include "glocal_core/run_config.h"

namespace glocal_ros {

class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

double requireDouble(const ros::NodeHandle& nh, const std::string& key);
int requireInt(const ros::NodeHandle& nh, const std::string& key);
bool requireBool(const ros::NodeHandle& nh, const std::string& key);
std::string requireString(const ros::NodeHandle& nh, const std::string& key);
std::vector<std::string> requireStringList(const ros::NodeHandle& nh, const std::string& key);

// Throws ParamError "param /ns/key = 'value': why".
[[noreturn]] void badParam(const ros::NodeHandle& nh, const std::string& key, const std::string& value,
                           const std::string& why);

// Loads the mission named by the `mission_file` parameter (MissionError on a bad file).
glocal::Mission loadMissionParam(const ros::NodeHandle& nh);

// Runs a glocal::validate* rule and turns its std::invalid_argument into a ParamError that names
// the parameter as resolved under `nh` (the run namespace).
template <typename Rule>
void checked(const ros::NodeHandle& nh, Rule rule) {
  try {
    rule();
  } catch (const std::invalid_argument& e) {
    const std::string ns = nh.getNamespace();
    throw ParamError("param " + (ns == "/" ? ns : ns + "/") + e.what());
  }
}

// The run seed (`seed`, >= 0).
std::uint64_t requireSeed(const ros::NodeHandle& nh);

// The run-wide keys (approach, tick_s, replan_model, replan_ticks), read and validated.
glocal::RunConfig loadSystemParams(const ros::NodeHandle& nh);

// Exit code of a node that stops on bad input (as glocal_plan).
constexpr int kBadInputExit = 2;

}  // namespace glocal_ros
