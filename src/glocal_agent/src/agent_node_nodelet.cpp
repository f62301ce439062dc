// The agent as a nodelet (docs/scale.md, "Agents as nodelets"): the same AgentNode, on the
// nodelet's node handles. Its callbacks run on its own single-threaded queue, as a node's do on
// its spinner, so the node's threading rules hold unchanged; many agents then share one process
// and their messages to each other travel as pointers, not bytes.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <boost/make_shared.hpp>
#include <exception>
#include <memory>
#include <utility>

#include "glocal_agent/agent_node.h"
#include "glocal_agent/agent_node_nodelet.h"

namespace glocal_agent {

class AgentNodelet : public nodelet::Nodelet {
 public:
  AgentNodelet() = default;  // pluginlib's: it reads the mission itself
  AgentNodelet(std::shared_ptr<const glocal::Mission> mission, std::shared_ptr<glocal_ros::SharedTimers> timers,
               std::shared_ptr<WorldUpdateCache> updates)
      : mission_(std::move(mission)), timers_(std::move(timers)), updates_(std::move(updates)) {}

 private:
  void onInit() override {
    try {
      node_ = std::make_unique<AgentNode>(getNodeHandle(), getPrivateNodeHandle(), mission_, timers_, updates_);
    } catch (const std::exception& e) {
      // A bad parameter or mission, as a node's main reports it; the process ends with it, so the
      // run does not wait for an agent that will never be ready.
      NODELET_FATAL("%s: %s", getName().c_str(), e.what());
      ros::shutdown();
    }
  }
  std::shared_ptr<const glocal::Mission> mission_;    // shared by agents_node's nodelets; null: read it
  std::shared_ptr<glocal_ros::SharedTimers> timers_;  // the process's (agents_node); null: its own
  std::shared_ptr<WorldUpdateCache> updates_;         // the process's (agents_node); null: its own
  std::unique_ptr<AgentNode> node_;
};

boost::shared_ptr<nodelet::Nodelet> makeAgentNodelet(std::shared_ptr<const glocal::Mission> mission,
                                                     std::shared_ptr<glocal_ros::SharedTimers> timers,
                                                     std::shared_ptr<WorldUpdateCache> updates) {
  return boost::make_shared<AgentNodelet>(std::move(mission), std::move(timers), std::move(updates));
}

}  // namespace glocal_agent

PLUGINLIB_EXPORT_CLASS(glocal_agent::AgentNodelet, nodelet::Nodelet)
