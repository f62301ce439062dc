# One failure and how it was repaired (part of MissionResult).
string agent                 # broken agent
uint32 tick                  # tick the failure was announced [ticks]
string repaired_by           # "agents" (local negotiation), "planner" (global re-plan) or "none"
string cause                 # "injected" | "crash" | "hang" (NotifyFailure.srv)
string kind                  # "full" | "partial"
string capability            # partial: the capability lost
