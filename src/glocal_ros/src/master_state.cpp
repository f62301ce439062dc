#include "glocal_ros/master_state.h"

#include <ros/network.h>
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <algorithm>

namespace glocal_ros {

namespace {
bool isArray(XmlRpc::XmlRpcValue& v) { return v.getType() == XmlRpc::XmlRpcValue::TypeArray; }

// The resolved names of the services the master lists (empty when it cannot be reached).
std::set<std::string> registeredServices() {
  std::set<std::string> services;
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", args, result, payload, /*wait_for_master=*/false)) return services;
  // payload = [publishers, subscribers, services], each a list of [name, [node, ...]].
  if (!isArray(payload) || payload.size() < 3 || !isArray(payload[2])) return services;
  for (int i = 0; i < payload[2].size(); ++i) {
    XmlRpc::XmlRpcValue& entry = payload[2][i];
    if (isArray(entry) && entry.size() >= 1 && entry[0].getType() == XmlRpc::XmlRpcValue::TypeString) {
      services.insert(static_cast<std::string>(entry[0]));
    }
  }
  return services;
}
}  // namespace

bool ServiceCensus::allRegistered(const ros::NodeHandle& nh, const std::vector<std::string>& services) {
  std::vector<std::string> missing;
  for (const auto& s : services) {
    const std::string name = nh.resolveName(s);
    if (!found_.count(name)) missing.push_back(name);
  }
  if (missing.empty()) return true;
  const ros::WallDuration period(std::max(0.05, 0.005 * static_cast<double>(services.size())));
  const ros::WallTime now = ros::WallTime::now();
  if (last_ask_.isZero() || now - last_ask_ >= period) {
    last_ask_ = now;
    const std::set<std::string> registered = registeredServices();
    std::vector<std::string> still;
    for (const auto& name : missing) {
      if (registered.count(name)) found_.insert(name);
      else still.push_back(name);
    }
    missing.swap(still);
  }
  missing_.clear();
  for (const auto& name : missing) missing_ += (missing_.empty() ? "" : " ") + name;
  return missing.empty();
}

bool nodeAnswers(const std::string& name) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = name;
  if (!ros::master::execute("lookupNode", args, result, payload, /*wait_for_master=*/false)) return false;
  if (payload.getType() != XmlRpc::XmlRpcValue::TypeString) return false;
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port)) return false;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue ping_args, ping_result;
  ping_args[0] = ros::this_node::getName();
  // A dead node's port refuses the connection at once.
  const bool answered = client.execute("getPid", ping_args, ping_result) && !client.isFault();
  client.close();
  return answered;
}

std::string silentNodes(const ros::NodeHandle& nh, const std::vector<std::string>& nodes,
                        const std::string& separator) {
  std::string silent;
  for (const std::string& node : nodes) {
    if (!nodeAnswers(nh.resolveName(node))) silent += (silent.empty() ? "" : separator) + node;
  }
  return silent;
}

}  // namespace glocal_ros
