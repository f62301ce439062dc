#pragma once
// One decoding of a keyframe for every agent of a process (docs/scale.md, "Agents as nodelets").
// Agents in one process get the same world update as one pointer; a keyframe names every task and
// every agent's route, and each agent looking every name up again was most of a nodelet
// manager's time at scale. An agent that takes a keyframe the cache does not hold decodes it; the
// others share that world, read-only, until an update changes theirs (HeldWorld copies it then).
#include <glocal_msgs/WorldUpdate.h>

#include <memory>
#include <mutex>

#include "glocal_agent/agent_core.h"
#include "glocal_core/mission.h"

namespace glocal_agent {

class KeyframeCache {
 public:
  // The world `keyframe` brings on `mission` (applyWorldUpdate on an empty world). The cache keeps
  // the latest keyframe decoded (by tick; a keyframe of another mission replaces it): a call with
  // that message (the same pointer) and the same mission object gets the same world. Thread-safe.
  // Throws like applyWorldUpdate (nothing is kept then), and std::invalid_argument when
  // `keyframe` is not one.
  std::shared_ptr<const WorldView> decode(const glocal::Mission& mission,
                                          const glocal_msgs::WorldUpdate::ConstPtr& keyframe);

 private:
  std::mutex mutex_;
  // The message is held, not only its address: while it lives no other message can take it.
  glocal_msgs::WorldUpdate::ConstPtr message_;
  const glocal::Mission* mission_ = nullptr;
  std::shared_ptr<const WorldView> world_;
};

// An agent's world, from the world updates it takes: after a keyframe the world the cache
// decoded (shared with the process's other agents), after a delta its own copy of it.
class HeldWorld {
 public:
  explicit HeldWorld(std::shared_ptr<KeyframeCache> cache) : cache_(std::move(cache)) {}
  // The world after `update`, applied on the one held. Throws like applyWorldUpdate; the world
  // held is then unusable until the next keyframe.
  const WorldView& apply(const glocal::Mission& mission, const glocal_msgs::WorldUpdate::ConstPtr& update);

 private:
  std::shared_ptr<KeyframeCache> cache_;
  std::shared_ptr<const WorldView> shared_;  // the keyframe's world, until a delta comes
  WorldView own_;                            // a copy of it with the deltas since applied
};

}  // namespace glocal_agent
