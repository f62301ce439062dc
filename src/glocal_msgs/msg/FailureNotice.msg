# Broadcast record that an agent has suffered a full failure.
string agent                 # name of the broken agent
uint32 tick                  # tick of the failure [ticks]
string cause                 # "injected" | "crash" | "hang" (NotifyFailure.srv)
