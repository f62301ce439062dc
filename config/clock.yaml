# Parameters of the clock node (namespace `clock`).

# Highest tick rate [ticks per wall second], >= 0; 0 = as fast as the barrier allows. Set it with
# replan_model: realtime so that wall time spent planning turns into ticks. Default: 0.
max_rate_hz: 0.0
