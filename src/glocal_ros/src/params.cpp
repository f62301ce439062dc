#include "glocal_ros/params.h"

#include "glocal_core/mission_io.h"
#include "glocal_core/mission_validation.h"

namespace glocal_ros {

namespace {
template <typename T>
T require(const ros::NodeHandle& nh, const std::string& key, const char* type) {
  const std::string name = nh.resolveName(key);
  if (!nh.hasParam(key)) throw ParamError("param " + name + ": required parameter is missing");
  T value{};
  if (!nh.getParam(key, value)) throw ParamError("param " + name + ": must be " + type);
  return value;
}
}  // namespace

double requireDouble(const ros::NodeHandle& nh, const std::string& key) {
  const std::string name = nh.resolveName(key);
  if (!nh.hasParam(key)) throw ParamError("param " + name + ": required parameter is missing");
  double value = 0.0;
  if (nh.getParam(key, value)) return value;
  int integer = 0;  // YAML "5" is an int; accept it where a real is asked for
  if (nh.getParam(key, integer)) return integer;
  throw ParamError("param " + name + ": must be a number");
}

int requireInt(const ros::NodeHandle& nh, const std::string& key) {
  // roscpp's getParam(int) truncates a real (5.7 -> 5): check the stored type instead.
  const std::string name = nh.resolveName(key);
  XmlRpc::XmlRpcValue value;
  if (!nh.getParam(key, value)) throw ParamError("param " + name + ": required parameter is missing");
  if (value.getType() != XmlRpc::XmlRpcValue::TypeInt) throw ParamError("param " + name + ": must be an integer");
  return static_cast<int>(value);
}
bool requireBool(const ros::NodeHandle& nh, const std::string& key) { return require<bool>(nh, key, "true or false"); }
std::string requireString(const ros::NodeHandle& nh, const std::string& key) {
  return require<std::string>(nh, key, "a string");
}

std::vector<std::string> requireStringList(const ros::NodeHandle& nh, const std::string& key) {
  return require<std::vector<std::string>>(nh, key, "a list of strings");
}

void badParam(const ros::NodeHandle& nh, const std::string& key, const std::string& value, const std::string& why) {
  throw ParamError("param " + nh.resolveName(key) + " = '" + value + "': " + why);
}

std::uint64_t requireSeed(const ros::NodeHandle& nh) {
  const int seed = requireInt(nh, "seed");
  if (seed < 0) badParam(nh, "seed", std::to_string(seed), "must be >= 0");
  return static_cast<std::uint64_t>(seed);
}

void readParam(const ros::NodeHandle& nh, const std::string& key, double& into) { into = requireDouble(nh, key); }
void readParam(const ros::NodeHandle& nh, const std::string& key, int& into) { into = requireInt(nh, key); }
void readParam(const ros::NodeHandle& nh, const std::string& key, std::string& into) { into = requireString(nh, key); }
void readParam(const ros::NodeHandle& nh, const std::string& key, std::vector<std::string>& into) {
  into = requireStringList(nh, key);
}
void readParam(const ros::NodeHandle& nh, const std::string& key, std::map<std::string, double>& into) {
  into.clear();
  if (!nh.hasParam(key)) return;
  XmlRpc::XmlRpcValue value;
  nh.getParam(key, value);
  if (value.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    throw ParamError("param " + nh.resolveName(key) + ": must be a mapping name: number");
  }
  for (auto it = value.begin(); it != value.end(); ++it) into[it->first] = requireDouble(nh, key + "/" + it->first);
}
glocal::RunConfig loadSystemParams(const ros::NodeHandle& nh) {
  glocal::RunConfig c;
  readParam(nh, "approach", c.approach);
  readTable(nh, "", [&](auto&& f) { glocal::visitSystemParams(c, f); });
  checked(nh, [&] { glocal::validateSystem(c); });
  return c;
}

void loadAgentParams(const ros::NodeHandle& nh, glocal::RunConfig& c, const std::vector<std::string>& agent_names) {
  readTable(nh, "agent/", [&](auto&& f) { glocal::visitAgentParams(c, f); });
  checked(nh, [&] { glocal::validateAgent(c, agent_names); });
}

void loadEnvironmentParams(const ros::NodeHandle& nh, glocal::RunConfig& c, std::size_t agent_count) {
  readTable(nh, "environment/", [&](auto&& f) { glocal::visitEnvironmentParams(c, f); });
  checked(nh, [&] { glocal::validateEnvironment(c, agent_count); });
}

void loadClockParams(const ros::NodeHandle& nh, glocal::RunConfig& c) {
  readTable(nh, "clock/", [&](auto&& f) { glocal::visitClockParams(c, f); });
  checked(nh, [&] { glocal::validateClock(c); });
}

glocal::Mission loadMissionParam(const ros::NodeHandle& nh) {
  const std::string path = requireString(nh, "mission_file");
  glocal::Mission mission = glocal::loadMission(path);
  return mission;
}

}  // namespace glocal_ros
