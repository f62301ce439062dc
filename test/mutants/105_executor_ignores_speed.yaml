rule: a robot drives at its own speed
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/route_executor.cpp
  anchor: |2
        : mission_(mission), home_(start), position_(start), speed_(speed > 0.0 ? speed : mission.v_max) {}
  replacement: |2
        : mission_(mission), home_(start), position_(start), speed_(mission.v_max + 0.0 * speed) {}
