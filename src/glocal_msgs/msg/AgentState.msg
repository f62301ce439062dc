# State of one operative agent (robot) at the end of a tick, published to the environment.
uint8 IDLE=0                 # not committed to any task
uint8 INTERACT=1             # negotiating, no task in execution
uint8 EXECUTE=2              # moving to / working on its tasks
uint8 INTERACT_EXECUTE=3     # negotiating while executing
uint8 BROKEN=4               # full failure: neither moves, completes nor replies (a partial
                             # failure leaves the agent in its other states, see lost_capabilities)

string agent                 # agent name (as in the mission file)
uint32 tick                  # tick this state belongs to [ticks]
float64 x                    # position [m]
float64 y                    # position [m]
uint8 state                  # one of the constants above
string current_task          # task it is travelling to or working on; empty when none
float64 work_done_s          # seconds of on-site work already done on current_task [s]
string[] allocated_tasks     # tasks still to do, in execution order (current_task first)
string[] completed_now       # tasks it completed during this tick
string[] lost_capabilities   # in world_state (set by the environment): capabilities this agent
                             # lost in partial failures; empty in the agents' own agent_state
