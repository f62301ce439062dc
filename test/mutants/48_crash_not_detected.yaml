rule: a dead agent process is detected (its liveness link drops) and recorded as a crash
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
- glocal_fault_agent_crash_mid_route_glocal
edits:
- file: src/glocal_environment/src/liveness_monitor.cpp
  anchor: |2
        if (down_checks_[a] >= kDropChecks) {
  replacement: |2
        if (false && down_checks_[a] >= kDropChecks) {
