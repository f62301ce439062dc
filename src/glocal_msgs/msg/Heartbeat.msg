# Agent -> environment, every agent/heartbeat_period_s wall seconds from the agent's main spinner:
# the agent is alive and its callbacks run. Silence for environment/agent_timeout_s = a hang.
string agent                 # mission agent name
uint64 seq                   # counts up from 0
