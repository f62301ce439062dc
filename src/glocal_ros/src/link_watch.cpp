#include "glocal_ros/link_watch.h"

#include <map>
#include <utility>

namespace glocal_ros {

namespace {
// Publishers per topic as the master lists them (empty if the master cannot be reached: then
// nothing is judged short).
std::map<std::string, std::size_t> registeredPublishers() {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  std::map<std::string, std::size_t> out;
  if (!ros::master::execute("getSystemState", args, result, payload, /*wait_for_master=*/false)) return out;
  if (payload.getType() != XmlRpc::XmlRpcValue::TypeArray || payload.size() < 1) return out;
  XmlRpc::XmlRpcValue& publishers = payload[0];
  if (publishers.getType() != XmlRpc::XmlRpcValue::TypeArray) return out;
  for (int i = 0; i < publishers.size(); ++i) {
    XmlRpc::XmlRpcValue& entry = publishers[i];
    if (entry.getType() != XmlRpc::XmlRpcValue::TypeArray || entry.size() < 2 ||
        entry[0].getType() != XmlRpc::XmlRpcValue::TypeString || entry[1].getType() != XmlRpc::XmlRpcValue::TypeArray) {
      continue;
    }
    out[static_cast<std::string>(entry[0])] = static_cast<std::size_t>(entry[1].size());
  }
  return out;
}
}  // namespace

LinkWatch::LinkWatch(ros::NodeHandle nh, double period_s, std::string owner) : nh_(nh), owner_(std::move(owner)) {
  timer_ = nh_.createWallTimer(ros::WallDuration(period_s), &LinkWatch::check, this);
}

void LinkWatch::watch(ros::Subscriber& sub, Make make) {
  sub = make();
  watched_.push_back({&sub, std::move(make), glocal::RelinkRule()});
}

void LinkWatch::stop() {
  timer_.stop();
  watched_.clear();
}

void LinkWatch::check(const ros::WallTimerEvent&) {
  if (watched_.empty()) return;
  const std::map<std::string, std::size_t> registered = registeredPublishers();
  for (Watched& w : watched_) {
    const std::string topic = w.sub->getTopic();
    const auto found = registered.find(topic);
    const std::size_t listed = found == registered.end() ? 0 : found->second;
    const std::size_t linked = w.sub->getNumPublishers();
    if (!w.rule.check(linked, listed)) continue;
    ROS_WARN("%s: %s has %zu publisher links but the master lists %zu publishers, for two checks in a row; "
             "subscribing anew (roscpp does not retry a failed link negotiation)",
             owner_.c_str(), topic.c_str(), linked, listed);
    w.sub->shutdown();
    *w.sub = w.make();
    ++relinked_;
  }
}

}  // namespace glocal_ros
