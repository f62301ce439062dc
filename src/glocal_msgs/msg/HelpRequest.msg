# Broadcast by the agent that holds a task's lock: who can take this task?
uint64 request_id            # unique per request (requester-scoped counter)
string requester             # agent name of the lock holder
string task                  # task to re-allocate
string capability            # capability the task needs
float64 x                    # task position [m]
float64 y                    # task position [m]
float64 duration_s           # on-site work [s]
uint32 tick                  # tick the request belongs to [ticks]
