# Published (latched) by the clock when a tick starts.
uint32 tick                  # tick number, 0 = first tick [ticks]
float64 sim_time_s           # simulated time at the start of the tick = tick * tick_s [s]
