# The real-time re-plan model at a clock capped at 50 ticks per wall second (README "Research: regimes").
replan_model: realtime
clock: {max_rate_hz: 50.0}
# latency rule: a re-plan costs about the GA wall time of a re-plan here (~0.08 s) x the rate.
agent: {expected_replan_ticks: 4}
