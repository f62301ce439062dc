rule: a failed agent gives up its own task locks, nobody else's
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/lock_table.cpp
  anchor: |2
        if (it->second == agent) {
  replacement: |2
        if (it->second == agent || !it->second.empty()) {
