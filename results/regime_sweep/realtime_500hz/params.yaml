# The real-time re-plan model at a clock capped at 500 ticks per wall second (README "Research: regimes").
replan_model: realtime
clock: {max_rate_hz: 500.0}
# latency rule: a re-plan costs about the GA wall time of a re-plan here (~0.08 s) x the rate.
agent: {expected_replan_ticks: 40}
