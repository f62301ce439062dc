# Sensitivity run: a planner call costs 60 ticks (one simulated minute at tick_s = 1 s) instead
# of the default 5, everything else as in results/paper_grid.
replan_ticks: 60
