#pragma once
// World states as a keyframe plus deltas (docs/design.md, "World state updates"): what the
// environment sends every tick beside the full `world_state`, and how a consumer holding world
// state t - 1 gets world state t from it, field for field.
#include <glocal_msgs/WorldState.h>
#include <glocal_msgs/WorldUpdate.h>

#include "glocal_core/mission.h"

namespace glocal_ros {

// The update from `before` to `after` (both as worldToMsg builds them: every mission agent, in
// the mission's order); a keyframe of `after` when `before` is null.
glocal_msgs::WorldUpdate worldUpdate(const glocal_msgs::WorldState* before, const glocal_msgs::WorldState& after);

// Whether `held` (the tick of the world state a consumer holds, -1 for none) can take `update`:
// a keyframe always, a delta only on top of its base. Older or repeated updates are not taken.
inline bool takesUpdate(long long held, const glocal_msgs::WorldUpdate& update) {
  if (static_cast<long long>(update.tick) <= held) return false;
  return update.keyframe || static_cast<long long>(update.base_tick) == held;
}
// Whether `update` is one that `held` missed the base of (a resync is due).
inline bool missedBase(long long held, const glocal_msgs::WorldUpdate& update) {
  return static_cast<long long>(update.tick) > held && !takesUpdate(held, update);
}

// Throws std::invalid_argument when `update`'s progressed lists differ in length or name an
// agent index the mission (of `agents` agents) does not have: every consumer checks this first.
void checkProgressed(const glocal_msgs::WorldUpdate& update, std::size_t agents);

// World state `update.tick` from `held` (world state update.base_tick, or anything for a
// keyframe), in place. Throws std::invalid_argument naming what does not fit the mission (an
// index or a name it does not have, a delta on a world of another size); `held` is then unusable.
void applyWorldUpdate(const glocal::Mission& mission, glocal_msgs::WorldState& held,
                      const glocal_msgs::WorldUpdate& update);

}  // namespace glocal_ros
