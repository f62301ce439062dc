#include "glocal_agent/agent_node_update_cache.h"

#include <stdexcept>

namespace glocal_agent {

namespace {

// The slot's value when it holds `message` decoded on `mission`; else `decode()`'s, kept unless
// the slot holds a later tick.
template <class Value, class Decode>
std::shared_ptr<const Value> decodedOnce(std::mutex& mutex, WorldUpdateCache::Slot<Value>& slot,
                                         const glocal::Mission& mission,
                                         const glocal_msgs::WorldUpdate::ConstPtr& message, Decode decode) {
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (slot.message == message && slot.mission == &mission) return slot.value;
  }
  // Decoded outside the lock: another thread may decode the same message meanwhile (two equal
  // results), and none waits for another's decoding.
  std::shared_ptr<const Value> value = decode();
  std::lock_guard<std::mutex> lock(mutex);
  // A thread that was slow with an older update does not evict a newer one: the agents still to
  // take the newer would each decode it again.
  if (slot.message && slot.mission == &mission && message->tick < slot.message->tick) return value;
  slot.message = message;
  slot.mission = &mission;
  slot.value = value;
  return value;
}

}  // namespace

std::shared_ptr<const WorldView> WorldUpdateCache::keyframe(const glocal::Mission& mission,
                                                            const glocal_msgs::WorldUpdate::ConstPtr& keyframe) {
  if (!keyframe || !keyframe->keyframe) throw std::invalid_argument("world update: not a keyframe");
  return decodedOnce(mutex_, keyframe_, mission, keyframe, [&] {
    auto world = std::make_shared<WorldView>();
    applyWorldUpdate(mission, *world, *keyframe);
    return world;
  });
}

std::shared_ptr<const DecodedUpdate> WorldUpdateCache::delta(const glocal::Mission& mission,
                                                             const glocal_msgs::WorldUpdate::ConstPtr& delta) {
  if (!delta || delta->keyframe) throw std::invalid_argument("world update: not a delta");
  return decodedOnce(mutex_, delta_, mission, delta,
                     [&] { return std::make_shared<const DecodedUpdate>(decodeWorldUpdate(mission, *delta)); });
}

const WorldView& HeldWorld::apply(const glocal::Mission& mission, const glocal_msgs::WorldUpdate::ConstPtr& update) {
  if (update->keyframe) {
    shared_.reset();  // none if the decoding throws (WorldFollower then takes no delta until a keyframe)
    shared_ = cache_->keyframe(mission, update);
    return *shared_;
  }
  const auto decoded = cache_->delta(mission, update);  // before the copy: a bad delta changes nothing
  if (shared_) {
    own_ = *shared_;  // assigned: own_'s vectors keep their memory (agent_core.cpp, observeWorld)
    shared_.reset();
  }
  applyDecodedUpdate(mission, own_, *decoded);
  return own_;
}

}  // namespace glocal_agent
