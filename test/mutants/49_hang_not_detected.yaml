rule: an agent silent for agent_timeout_s is declared failed (hang)
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
- glocal_fault_agent_hang_glocal
edits:
- file: src/glocal_environment/src/liveness_monitor.cpp
  anchor: |2
        } else if (silent > timeout_s_) {
  replacement: |2
        } else if (false && silent > timeout_s_) {
