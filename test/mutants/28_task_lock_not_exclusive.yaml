rule: one negotiator per task
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/lock_table.cpp
  anchor: |2
      return LockResult{inserted || it->second == agent, it->second};
  replacement: |2
      return LockResult{true, it->second};
