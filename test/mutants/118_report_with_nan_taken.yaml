rule: an agent state with a number that is not finite, an unknown state code or a task out of range is refused
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/environment_session.cpp
  anchor: |2
      if (!validReport(report)) return false;
  replacement: ""
