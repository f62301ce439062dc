#include "glocal_agent/agent_node_world.h"

#include <glocal_msgs/WorldResync.h>

#include <utility>

#include "glocal_agent/agent_messages.h"
#include "glocal_ros/world_update_messages.h"

namespace glocal_agent {

WorldFollower::WorldFollower(ros::NodeHandle& nh, const glocal::Mission& mission, std::string agent)
    : mission_(mission), agent_(std::move(agent)) {
  resync_pub_ =
      nh.advertise<glocal_msgs::WorldResync>("world_resync", 2 * mission.agents.size());  // shared: agent_node.cpp
}

const WorldView* WorldFollower::take(const glocal_msgs::WorldUpdate& update) {
  if (glocal_ros::missedBase(held_tick_, update)) {
    glocal_msgs::WorldResync ask;
    ask.requester = agent_;
    ask.held_tick = held_tick_;
    resync_pub_.publish(ask);
    return nullptr;
  }
  if (!glocal_ros::takesUpdate(held_tick_, update)) return nullptr;
  held_tick_ = -1;  // until the update is in whole
  applyWorldUpdate(mission_, held_, update);
  held_tick_ = update.tick;
  return &held_;
}

}  // namespace glocal_agent
