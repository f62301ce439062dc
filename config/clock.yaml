# Parameters of the clock node (namespace `clock`).

# Highest tick rate [ticks per wall second], >= 0; 0 = as fast as the barrier allows. Set it with
# replan_model: realtime so that wall time spent planning turns into ticks. Default: 0.
max_rate_hz: 0.0
# Nodes that only listen (a test checker, a recorder) and must see tick 0: the clock waits for a
# READY tick_report from each of them before it starts, but never for their tick reports. The
# launch arg `observers` sets it, e.g. observers:=[mission_checker]. Default: none.
observers: []
