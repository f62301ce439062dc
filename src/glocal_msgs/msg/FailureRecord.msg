# One injected failure and how it was repaired (part of MissionResult).
string agent                 # broken agent
uint32 tick                  # tick of injection [ticks]
string repaired_by           # "agents" (local negotiation) or "planner" (global re-plan)
