#pragma once
// Required ROS parameters: a missing or wrongly typed one throws ParamError naming the fully
// resolved parameter, so every node fails loudly at start-up instead of running on defaults.
#include <ros/node_handle.h>

#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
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

// One parameter of a table (glocal/run_config.h), read by its member's type; an enum setting is
// parsed here, so a bad one is a ParamError naming the resolved parameter.
void readParam(const ros::NodeHandle& nh, const std::string& key, double& into);
void readParam(const ros::NodeHandle& nh, const std::string& key, int& into);
void readParam(const ros::NodeHandle& nh, const std::string& key, std::string& into);
void readParam(const ros::NodeHandle& nh, const std::string& key, std::vector<std::string>& into);
// A mapping name: number; absent = empty (an empty YAML mapping leaves no parameter behind).
void readParam(const ros::NodeHandle& nh, const std::string& key, std::map<std::string, double>& into);
// Every enum of run_config.h, by its names (glocal::parseInto).
template <typename E, typename = std::enable_if_t<std::is_enum_v<E>>>
void readParam(const ros::NodeHandle& nh, const std::string& key, E& into) {
  const std::string text = requireString(nh, key);
  checked(nh, [&] { glocal::parseInto(key, text, into); });
}

// Reads every key of a parameter table under `prefix` (e.g. "environment/") of `nh`.
template <typename Table>
void readTable(const ros::NodeHandle& nh, const std::string& prefix, Table table) {
  table([&](const char* key, auto& member) { readParam(nh, prefix + key, member); });
}

// The run-wide keys (approach and the system table), read and validated.
glocal::RunConfig loadSystemParams(const ros::NodeHandle& nh);
// The agent/, environment/ and clock/ tables, read into `c` and validated.
void loadAgentParams(const ros::NodeHandle& nh, glocal::RunConfig& c, const std::vector<std::string>& agent_names);
void loadEnvironmentParams(const ros::NodeHandle& nh, glocal::RunConfig& c, std::size_t agent_count);
void loadClockParams(const ros::NodeHandle& nh, glocal::RunConfig& c);

// Exit code of a node that stops on bad input (as glocal_plan).
constexpr int kBadInputExit = 2;

}  // namespace glocal_ros
