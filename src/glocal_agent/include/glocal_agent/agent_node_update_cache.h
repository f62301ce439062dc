#pragma once
// One decoding of each world update for every agent of a process (docs/design.md, "Agents as
// nodelets"). Agents in one process get the same world update as one pointer; a keyframe names
// every task and every agent's route, a delta the routes that changed, and each agent looking
// every name up again was most of a nodelet manager's time at scale. An agent that takes an
// update the cache does not hold decodes it; the others use that decoding. A keyframe's world is
// shared read-only until a delta changes an agent's (HeldWorld copies it then); a delta's
// indices are applied by each agent to its own world.
#include <glocal_msgs/WorldUpdate.h>

#include <memory>
#include <mutex>

#include "glocal_agent/agent_core.h"
#include "glocal_agent/agent_messages.h"
#include "glocal_core/mission.h"

namespace glocal_agent {

class WorldUpdateCache {
 public:
  // The world `keyframe` brings on `mission` (applyWorldUpdate on an empty world), and the
  // decoding of `delta` (decodeWorldUpdate). Each kind keeps its latest update decoded (by tick;
  // one of another mission replaces it): a call with that message (the same pointer) and the
  // same mission object gets the same result. Thread-safe. Throws like applyWorldUpdate (nothing
  // is kept then), and std::invalid_argument when the update is not of the kind.
  std::shared_ptr<const WorldView> keyframe(const glocal::Mission& mission,
                                            const glocal_msgs::WorldUpdate::ConstPtr& keyframe);
  std::shared_ptr<const DecodedUpdate> delta(const glocal::Mission& mission,
                                             const glocal_msgs::WorldUpdate::ConstPtr& delta);

  template <class Value>
  struct Slot {
    // The message is held, not only its address: while it lives no other message can take it.
    glocal_msgs::WorldUpdate::ConstPtr message;
    const glocal::Mission* mission = nullptr;
    std::shared_ptr<const Value> value;
  };

 private:
  std::mutex mutex_;
  Slot<WorldView> keyframe_;
  Slot<DecodedUpdate> delta_;
};

// An agent's world, from the world updates it takes: after a keyframe the world the cache
// decoded (shared with the process's other agents), after a delta its own copy of it.
class HeldWorld {
 public:
  explicit HeldWorld(std::shared_ptr<WorldUpdateCache> cache) : cache_(std::move(cache)) {}
  // The world after `update`, applied on the one held. Throws like applyWorldUpdate; the world
  // held is then unusable until the next keyframe.
  const WorldView& apply(const glocal::Mission& mission, const glocal_msgs::WorldUpdate::ConstPtr& update);

 private:
  std::shared_ptr<WorldUpdateCache> cache_;
  std::shared_ptr<const WorldView> shared_;  // the keyframe's world, until a delta comes
  WorldView own_;                            // a copy of it with the deltas since applied
};

}  // namespace glocal_agent
