# Calibration candidate (scripts/calibrate.py).
agent: {strategy_planner_factor: 1.25}
