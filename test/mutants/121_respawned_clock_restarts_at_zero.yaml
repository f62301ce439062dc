rule: a respawned clock resumes at the current tick instead of waiting for tick 0 again
tests:
- glocal_fault_clock_crash_mid_route
edits:
- file: src/glocal_clock/src/clock_node.cpp
  anchor: |2
      nh_.getParam("clock/started", resuming_);
  replacement: ""
