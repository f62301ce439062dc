#include "glocal_ros/master_state.h"

#include <ros/ros.h>

#include <algorithm>

namespace glocal_ros {

namespace {
bool isArray(XmlRpc::XmlRpcValue& v) { return v.getType() == XmlRpc::XmlRpcValue::TypeArray; }
}  // namespace

MasterState queryMasterState() {
  MasterState state;
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", args, result, payload, /*wait_for_master=*/false)) return state;
  // payload = [publishers, subscribers, services], each a list of [name, [node, ...]].
  if (!isArray(payload) || payload.size() < 3) return state;
  state.reached = true;
  auto entries = [](XmlRpc::XmlRpcValue& list, auto&& take) {
    if (!isArray(list)) return;
    for (int i = 0; i < list.size(); ++i) {
      XmlRpc::XmlRpcValue& entry = list[i];
      if (!isArray(entry) || entry.size() < 2 || entry[0].getType() != XmlRpc::XmlRpcValue::TypeString ||
          !isArray(entry[1])) {
        continue;
      }
      take(static_cast<std::string>(entry[0]), static_cast<std::size_t>(entry[1].size()));
    }
  };
  entries(payload[0], [&](const std::string& topic, std::size_t count) { state.publishers[topic] = count; });
  entries(payload[2], [&](const std::string& service, std::size_t) { state.services.insert(service); });
  return state;
}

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
    const MasterState master = queryMasterState();
    std::vector<std::string> still;
    for (const auto& name : missing) {
      if (master.services.count(name)) found_.insert(name);
      else still.push_back(name);
    }
    missing.swap(still);
  }
  missing_.clear();
  for (const auto& name : missing) missing_ += (missing_.empty() ? "" : " ") + name;
  return missing.empty();
}

}  // namespace glocal_ros
