#pragma once
// The world as an agent follows it (docs/design.md, "World state updates"): the environment's
// `world_update`s applied one on top of the other, from a keyframe. An update whose base this
// agent does not hold (one went missing: a lossy link, a full queue) is not taken; the agent asks
// for a keyframe on `world_resync` instead, and goes on from it.
#include <glocal_msgs/WorldUpdate.h>
#include <ros/ros.h>

#include <memory>
#include <string>

#include "glocal_agent/agent_core.h"
#include "glocal_agent/agent_node_update_cache.h"
#include "glocal_core/mission.h"
#include "glocal_ros/shared_timers.h"

namespace glocal_agent {

class WorldFollower {
 public:
  // `timers`: the node's shared timers (the retry below); `updates`: its process's decoder.
  WorldFollower(ros::NodeHandle& nh, const glocal::Mission& mission, std::string agent,
                glocal_ros::SharedTimers& timers, std::shared_ptr<WorldUpdateCache> updates);
  // The world `update` brings, when this agent can take it (the next one, or a keyframe);
  // nothing for a repeat or an update it missed the base of (then a keyframe is asked for).
  // Throws like applyWorldUpdate; the agent then asks for a keyframe at the next update.
  const WorldView* take(const glocal_msgs::WorldUpdate::ConstPtr& update);
  // Tick `tick` came: it runs from world state tick - 1. While that is missing (its update, or
  // the keyframe asked for, was lost, or it could not be applied), a keyframe is asked for
  // every second: in lockstep nothing else would bring it, since the next update needs this
  // agent's state first.
  void awaiting(std::uint32_t tick);
  std::uint32_t resyncSubscribers() const { return resync_pub_.getNumSubscribers(); }

 private:
  void askForKeyframe();

  const glocal::Mission& mission_;
  const std::string agent_;
  ros::NodeHandle nh_;
  ros::Publisher resync_pub_;
  long long awaited_world_ = -1;  // the world state the latest tick runs from
  HeldWorld held_;
  long long held_tick_ = -1;               // the tick of held_; -1: none yet (or lost to a bad update)
  glocal_ros::SharedTimers::Timer retry_;  // while a tick waits for its world state (last: stops first)
};

}  // namespace glocal_agent
