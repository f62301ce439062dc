# Merged state of the world, broadcast by the environment every tick.
uint32 tick                  # tick the state describes [ticks]
AgentState[] agents          # every agent, including broken ones
string[] completed_tasks     # tasks completed by anyone so far
string[] broken_agents       # agents that have failed
bool replan_pending          # a global re-plan has been requested and not yet delivered
uint32 replan_requested_tick # tick the pending (or last) re-plan was requested at [ticks]
