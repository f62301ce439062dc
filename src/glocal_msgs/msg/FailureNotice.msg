# Broadcast record that an agent has failed (fully, or partially: one capability lost).
string agent                 # name of the broken agent
uint32 tick                  # tick of the failure [ticks]
string cause                 # "injected" | "crash" | "hang" | "navigation" (NotifyFailure.srv)
string kind                  # "full" (the agent broke) | "partial" (it lost `capability` only) |
                             # "blocked" (its navigation could not reach a task; it stays)
string capability            # partial: the capability lost; "" for a full failure
