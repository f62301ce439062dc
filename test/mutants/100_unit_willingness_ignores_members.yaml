rule: a helper without every capability of the unit is unwilling
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/agent_core.cpp
  anchor: |2
        if (!glocal::canDo(capabilities_, mission_.tasks[member].capability)) needed = mission_.tasks[member].capability;
  replacement: |2
        (void)member;
