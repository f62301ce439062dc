# One input of the clock barrier: a participant (agent or "environment") is done with a tick.
uint8 UPDATE=0               # finished its update (and any negotiation) for `tick`; an agent sends
                             # it only in a tick the environment's report names it in `awaited`
uint8 READY=1                # connected and holding the initial plan; `tick` unused
uint8 LEAVING=2              # finished `tick` and leaves the barrier (the agent has broken)

string reporter              # agent name or "environment"
uint32 tick                  # tick the report belongs to [ticks]
uint8 kind                   # one of the constants above
string[] awaited             # the environment's UPDATE: the agents it told of a failure or an
                             # allocation round in `tick`; the clock also waits for their UPDATEs
