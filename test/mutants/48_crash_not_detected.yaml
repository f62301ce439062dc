rule: a dead agent process is detected (its liveness link drops) and recorded as a crash
tests:
- glocal_fault_agent_crash_mid_route_glocal
edits:
- file: src/glocal_environment/src/environment_node_faults.cpp
  anchor: |2
          if (was_linked && !linked) {
  replacement: |2
          if (false && was_linked && !linked) {
