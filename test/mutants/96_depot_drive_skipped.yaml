rule: after its last task a robot drives to the nearest depot
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/agent_core.cpp
  anchor: |2
        completed_now_ = executor_.advance(tick_s_, !replanPendingForMe());
  replacement: |2
        completed_now_ = executor_.advance(tick_s_, false);
