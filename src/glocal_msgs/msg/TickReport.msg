# "I have finished my update for this tick": one input of the clock barrier.
string reporter              # agent name or "environment"
uint32 tick                  # tick the update belongs to [ticks]
