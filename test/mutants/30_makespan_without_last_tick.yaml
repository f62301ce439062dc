rule: makespan = last completion tick + 1
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
- mission_zero_failures
edits:
- file: src/glocal_environment/src/world_book.cpp
  anchor: |2
      return any ? last + 1 : 0;
  replacement: |2
      return any ? last : 0;
