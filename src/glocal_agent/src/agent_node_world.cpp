#include "glocal_agent/agent_node_world.h"

#include <glocal_msgs/WorldResync.h>

#include <algorithm>
#include <utility>

#include "glocal_agent/agent_messages.h"
#include "glocal_ros/world_update_messages.h"

namespace glocal_agent {

WorldFollower::WorldFollower(ros::NodeHandle& nh, const glocal::Mission& mission, std::string agent,
                             glocal_ros::SharedTimers& timers, std::shared_ptr<WorldUpdateCache> updates)
    : mission_(mission), agent_(std::move(agent)), nh_(nh), held_(std::move(updates)) {
  // Sized for the team: agents as nodelets share one publication (agent_node.cpp).
  resync_pub_ = nh_.advertise<glocal_msgs::WorldResync>("world_resync", 2 * mission.agents.size());
  retry_ = timers.every(
      1.0, nh_.getCallbackQueue(),
      [this] {
        if (held_tick_ < awaited_world_) askForKeyframe();
      },
      /*started=*/false);
}

void WorldFollower::askForKeyframe() {
  glocal_msgs::WorldResync ask;
  ask.requester = agent_;
  ask.held_tick = held_tick_;
  resync_pub_.publish(ask);
}

void WorldFollower::awaiting(std::uint32_t tick) {
  awaited_world_ = std::max(awaited_world_, static_cast<long long>(tick) - 1);
  // A tick ahead of its world state is normal (two links); one still waiting a second later is not.
  if (held_tick_ < awaited_world_) retry_.start();
}

const WorldView* WorldFollower::take(const glocal_msgs::WorldUpdate::ConstPtr& update) {
  if (glocal_ros::missedBase(held_tick_, *update)) {
    askForKeyframe();
    return nullptr;
  }
  if (!glocal_ros::takesUpdate(held_tick_, *update)) return nullptr;
  held_tick_ = -1;  // until the update is in whole
  const WorldView& world = held_.apply(mission_, update);
  held_tick_ = update->tick;
  if (held_tick_ >= awaited_world_) retry_.stop();
  return &world;
}

}  // namespace glocal_agent
