rule: linked pending tasks are negotiated as one unit, by its head
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
- _ctest_glocal_system_tests_rostest_precedence__approach_glocal__failures_2.test
edits:
- file: src/glocal_agent/src/agent_core.cpp
  anchor: |2
      pending = glocal::unitHeads(groups_, pending, world_.completed);
  replacement: |2
      (void)groups_;
