# First completion of one task.
string task                  # task name
string agent                 # agent that completed it
uint32 tick                  # tick of completion [ticks]
