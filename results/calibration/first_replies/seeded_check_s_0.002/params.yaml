# Calibration candidate (scripts/calibrate.py).
agent: {reply_policy: first_seeded, seeded_check_s: 0.002}
