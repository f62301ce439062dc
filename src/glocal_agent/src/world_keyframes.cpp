#include "glocal_agent/world_keyframes.h"

#include <stdexcept>

#include "glocal_agent/agent_messages.h"

namespace glocal_agent {

std::shared_ptr<const WorldView> KeyframeCache::decode(const glocal::Mission& mission,
                                                       const glocal_msgs::WorldUpdate::ConstPtr& keyframe) {
  if (!keyframe || !keyframe->keyframe) throw std::invalid_argument("world update: not a keyframe");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (message_ == keyframe && mission_ == &mission) return world_;
  }
  // Decoded outside the lock: another thread may decode the same message meanwhile (two equal
  // worlds), and none waits for another's decoding.
  auto world = std::make_shared<WorldView>();
  applyWorldUpdate(mission, *world, *keyframe);
  std::lock_guard<std::mutex> lock(mutex_);
  // A thread that was slow with an older keyframe does not evict a newer one: the agents still to
  // take the newer would each decode it again.
  if (message_ && mission_ == &mission && keyframe->tick < message_->tick) return world;
  message_ = keyframe;
  mission_ = &mission;
  world_ = world;
  return world;
}

const WorldView& HeldWorld::apply(const glocal::Mission& mission, const glocal_msgs::WorldUpdate::ConstPtr& update) {
  if (update->keyframe) {
    shared_.reset();  // none if the decoding throws (WorldFollower then takes no delta until a keyframe)
    shared_ = cache_->decode(mission, update);
    return *shared_;
  }
  if (shared_) {
    own_ = *shared_;  // assigned: own_'s vectors keep their memory (agent_core.cpp, observeWorld)
    shared_.reset();
  }
  applyWorldUpdate(mission, own_, *update);
  return own_;
}

}  // namespace glocal_agent
