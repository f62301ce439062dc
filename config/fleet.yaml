# fleet_sim_node (glocal_fleet): the fleet stand-in behind move_base, for tests (docs/robots.md).
rate_hz: 20.0      # [Hz, wall] how often the robots are stepped and their tf and odometry published; > 0
faults: []         # injected faults, "ROBOT:KIND@SECONDS" (KIND stop | abort | freeze, seconds after
                   # the start), e.g. ["agent_3:abort@5", "agent_5:stop@10"]
