# What changed in the world from world state `base_tick` to world state `tick`, broadcast by the
# environment every tick beside `world_state` (docs/design.md, "World state updates"). A
# consumer that holds world state base_tick and applies this update holds world state tick,
# field for field as `world_state` gives it. A keyframe holds the whole world and applies to
# anything; the environment sends one every environment/world_keyframe_period_ticks ticks, as its
# first, after a respawn, and when a consumer asks (`world_resync`).
uint32 tick                      # tick of the world state this update brings [ticks]
uint32 base_tick                 # world state it applies to [ticks] (a keyframe: = tick)
bool keyframe                    # true: `changed` names every agent, the lists are complete
# Agents whose only change is their motion and on-site work, by index in the mission's agents:
uint32[] progressed
float64[] progressed_x           # their positions [m], in the order of `progressed`
float64[] progressed_y           # [m]
float64[] progressed_work_done_s # [s]
AgentState[] changed             # complete entries (as in world_state) of the other agents that changed
string[] completed_tasks         # tasks completed since base_tick, in the mission's order
string[] broken_agents           # agents failed since base_tick, in the mission's order
bool replan_pending              # as in world_state
uint32 replan_requested_tick     # as in world_state [ticks]
