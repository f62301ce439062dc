# Run-wide parameters, loaded into the run's namespace and read by every node.

# Simulated seconds per clock tick [s], > 0. Default: 1.0.
tick_s: 1.0
# How a re-plan is charged in ticks (docs/design.md §3). Default: deterministic.
#   deterministic: the new plan takes effect replan_ticks ticks after the request; agents idle
#                  meanwhile; the same seed gives the same result file.
#   realtime:      the plan takes effect when it arrives; the clock keeps ticking (at most
#                  clock/max_rate_hz ticks per wall second) while the GA computes.
replan_model: deterministic
# Ticks a planner call costs in the deterministic model, >= 2 (the request tick and the tick in
# which the agents stop). Default: 5.
replan_ticks: 5
