#include "glocal_ros/link_watch.h"

#include <ros/network.h>
#include <ros/xmlrpc_manager.h>

#include <utility>

namespace glocal_ros {

namespace {
// The XML-RPC URIs of a topic's publishers, as the master answers a (repeated, idempotent)
// registerSubscriber; "*" leaves the topic's known type as it is.
bool publisherUris(const std::string& topic, XmlRpc::XmlRpcValue& uris) {
  XmlRpc::XmlRpcValue args, result;
  args[0] = ros::this_node::getName();
  args[1] = topic;
  args[2] = std::string("*");
  args[3] = ros::XMLRPCManager::instance()->getServerURI();
  if (!ros::master::execute("registerSubscriber", args, result, uris, /*wait_for_master=*/false)) return false;
  return uris.getType() == XmlRpc::XmlRpcValue::TypeArray;
}

// Tells this node's own XML-RPC server the topic's publishers, exactly as the master's
// publisherUpdate call does. roscpp then negotiates with every publisher that has neither a link
// nor a negotiation under way (Subscription::pubUpdate) and leaves the links to listed ones alone.
bool sendPublisherUpdate(const std::string& topic, XmlRpc::XmlRpcValue& uris) {
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(ros::XMLRPCManager::instance()->getServerURI(), host, port)) return false;
  XmlRpc::XmlRpcClient self(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue args, result;
  args[0] = std::string("/master");
  args[1] = topic;
  args[2] = uris;
  const bool ok = self.execute("publisherUpdate", args, result);
  self.close();
  return ok;
}
}  // namespace

LinkWatch::LinkWatch(ros::NodeHandle nh, double period_s, std::string owner) : nh_(nh), owner_(std::move(owner)) {
  timer_ = nh_.createWallTimer(ros::WallDuration(period_s), &LinkWatch::check, this);
}

void LinkWatch::watch(ros::Subscriber& sub, Make make) { watchLatched(sub, std::move(make), nullptr); }

void LinkWatch::watchLatched(ros::Subscriber& sub, Make make, std::function<bool()> received) {
  sub = make();
  watched_.push_back({&sub, glocal::RelinkRule(), std::move(make), std::move(received), glocal::LatchedRule()});
}

void LinkWatch::stop() {
  timer_.stop();
  watched_.clear();
}

void LinkWatch::check(const ros::WallTimerEvent&) {
  for (Watched& w : watched_) {
    const std::string topic = w.sub->getTopic();
    // One small master call per subscription (its topic's publishers only): getSystemState
    // lists every topic of the run, some 200 kB at 200 agents, and every node asking for it
    // every check saturated the master before tick 0.
    XmlRpc::XmlRpcValue uris;
    if (!publisherUris(topic, uris)) continue;  // master not reached: nothing is judged short
    const std::size_t listed = static_cast<std::size_t>(uris.size());
    const std::size_t linked = w.sub->getNumPublishers();
    if (w.received && w.latched.check(w.received(), linked, listed)) {
      // INFO: a planner still computing plan 0 looks the same, and is normal.
      ROS_INFO(
          "%s: %s is linked to its %zu publisher(s) but its latched message has not come in three checks; "
          "subscribing anew (a new link brings it)",
          owner_.c_str(), topic.c_str(), linked);
      *w.sub = w.make();
      w.rule = glocal::RelinkRule();
      continue;
    }
    if (!w.rule.check(linked, listed)) continue;
    // Remaking the whole subscription instead would drop every working link too; at 100 agents
    // linking them again takes longer than the check period, and start-up never converged.
    ROS_WARN("%s: %s has %zu publisher links but the master lists %zu publishers, for two checks in a row; "
             "negotiating the missing links again (roscpp does not retry a failed link negotiation)",
             owner_.c_str(), topic.c_str(), linked, listed);
    sendPublisherUpdate(topic, uris);  // one that does not get through is seen short at a later check
  }
}

}  // namespace glocal_ros
