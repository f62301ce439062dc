# Parameters of the environment node (namespace `environment`).

# Failures to inject, in [0, agents - 1] (the launch arg `failures` sets it). Default: 0.
failures: 0
# What a failure takes from its victim (the launch arg `failure_kind` sets it). Default: full.
#   full:    the agent breaks (the paper).
#   partial: one capability, chosen among those its pending tasks need and that another live agent
#            has; the agent keeps doing the tasks it still can, the others are repaired.
#   mixed:   full or partial, drawn (seeded) for each failure; partial only where possible.
failure_kind: full
# Paper eq. 5: t_f = randint(low * m_D, high * m_D) + t_rp, m_D = estimated remaining mission
# duration [ticks] at the last re-plan t_rp. Defaults: 0.2 and 0.8 (paper).
failure_window_low: 0.2
failure_window_high: 0.8
# After a local repair t_rp = t_f + this [ticks] (paper: 3). Default: 3.
local_repair_ticks: 3
# Result file written when the mission ends; "" = none (the launch arg `result` sets it).
result_file: ""
# Wall seconds without a completed tick before the environment gives up with an error (a dead
# or hung node must not hang the run) [s], > 0. Default: 60.
stall_timeout_s: 60.0
# Wall seconds without a heartbeat after which a live agent is declared failed with cause `hang`
# (a crashed agent is declared failed as soon as its connection drops), > 0. Default: 5.0.
agent_timeout_s: 5.0
# Ticks between two keyframes (the whole world) on `world_update`, which the agents read: the
# ticks between carry only what changed (docs/design.md, "World state updates"). `world_state`
# still carries the whole world every tick. 1 = every update a keyframe [ticks], >= 1. Default: 100.
world_keyframe_period_ticks: 100
