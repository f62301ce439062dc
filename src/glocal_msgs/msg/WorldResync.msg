# A consumer of `world_update` that missed one (it holds another tick than the next update's
# base) asks the environment for a keyframe of the latest world state.
string requester                 # who asks (an agent's name, or another node's)
int64 held_tick                  # the world state it holds [ticks]; -1: none
