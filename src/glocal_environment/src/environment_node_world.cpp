#include "glocal_environment/environment_node_world.h"

#include <utility>

#include "glocal_ros/world_update_messages.h"

namespace glocal_environment {

WorldBroadcast::WorldBroadcast(ros::NodeHandle& nh, glocal_ros::LinkWatch& links, const glocal::Mission& mission,
                               const glocal_ros::Senders& senders, int keyframe_period, double resend_s,
                               std::function<bool()> again)
    : keyframe_period_(static_cast<std::uint32_t>(keyframe_period)), mission_(mission), senders_(senders) {
  state_pub_.advertise(nh, "world_state", 4, resend_s, again);
  update_pub_.advertise(nh, "world_update", 4, resend_s, again);
  links.subscribe(resync_sub_, nh, "world_resync", 64, &WorldBroadcast::onResync, this);
  get_srv_ = nh.advertiseService("get_world_state", &WorldBroadcast::onGet, this);
}

void WorldBroadcast::publish(glocal_msgs::WorldState world) {
  std::lock_guard<std::mutex> lock(mutex_);
  // A tick published again (a respawn announces its last closed tick once more) goes whole.
  const bool keyframe = !last_ || world.tick % keyframe_period_ == 0 || world.tick <= last_->tick;
  update_pub_.publish(glocal_ros::worldUpdate(keyframe ? nullptr : &*last_, world));
  state_pub_.publish(world);
  last_ = std::move(world);
}

void WorldBroadcast::onResync(const ros::MessageEvent<const glocal_msgs::WorldResync>& event) {
  const glocal_msgs::WorldResync& msg = *event.getMessage();
  if (mission_.agentIndex(msg.requester) < 0 || !senders_.isAgent(event.getPublisherName(), msg.requester)) {
    GLOCAL_REFUSED("environment: refused a world_resync in the name of '%s' from %s", msg.requester.c_str(),
                   event.getPublisherName().c_str());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (last_) update_pub_.publish(glocal_ros::worldUpdate(nullptr, *last_));
}

bool WorldBroadcast::onGet(glocal_msgs::GetWorldState::Request&, glocal_msgs::GetWorldState::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  res.available = last_.has_value();
  if (last_) res.world = *last_;
  return true;
}

}  // namespace glocal_environment
