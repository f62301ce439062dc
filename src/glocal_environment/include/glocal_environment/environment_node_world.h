#pragma once
// The environment's world outputs (docs/design.md, "World state updates"): the whole world state
// on `world_state` every tick (rosbag, the viz, the planner, checkers), and on `world_update`
// only what changed since the previous one, which is what the agents read: at 100 agents the
// whole world, read by every agent every tick, cost most of a tick. A keyframe (the whole world)
// goes out on `world_update` every `keyframe_period` ticks, as the first one, and when a consumer
// that missed an update asks (`world_resync`, taken from the asking agent's node only, so a
// stray node cannot make every agent read the whole world); `get_world_state` serves a late
// joiner.
// publish() may be called from any thread.
#include <glocal_msgs/GetWorldState.h>
#include <glocal_msgs/WorldResync.h>
#include <glocal_msgs/WorldState.h>
#include <glocal_msgs/WorldUpdate.h>
#include <ros/ros.h>

#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "glocal_core/mission.h"
#include "glocal_ros/link_watch.h"
#include "glocal_ros/repeating_publisher.h"
#include "glocal_ros/senders.h"

namespace glocal_environment {

class WorldBroadcast {
 public:
  // `resend_s` > 0 (lossy links): the latest of each goes again every resend_s while `again()`.
  // The resync subscription is made through `links` (made again if its negotiation failed:
  // every agent waits for it before tick 0).
  // A resync is taken only from the node of a mission agent (`senders`, which outlives this).
  WorldBroadcast(ros::NodeHandle& nh, glocal_ros::LinkWatch& links, const glocal::Mission& mission,
                 const glocal_ros::Senders& senders, int keyframe_period, double resend_s, std::function<bool()> again);
  void publish(glocal_msgs::WorldState world);
  std::uint32_t stateSubscribers() const { return state_pub_.subscribers(); }
  std::uint32_t updateSubscribers() const { return update_pub_.subscribers(); }

 private:
  void onResync(const ros::MessageEvent<const glocal_msgs::WorldResync>& event);
  bool onGet(glocal_msgs::GetWorldState::Request& req, glocal_msgs::GetWorldState::Response& res);

  const std::uint32_t keyframe_period_;
  glocal_ros::RepeatingPublisher<glocal_msgs::WorldState> state_pub_;
  glocal_ros::RepeatingPublisher<glocal_msgs::WorldUpdate> update_pub_;
  ros::Subscriber resync_sub_;
  ros::ServiceServer get_srv_;
  std::mutex mutex_;
  std::optional<glocal_msgs::WorldState> last_;  // guarded by mutex_: the world last published
  const glocal::Mission& mission_;
  const glocal_ros::Senders& senders_;
};

}  // namespace glocal_environment
