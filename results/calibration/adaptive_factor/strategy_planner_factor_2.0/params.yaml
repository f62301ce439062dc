# Calibration candidate (scripts/calibrate.py).
agent: {strategy_planner_factor: 2.0}
