rule: a precedence cycle is rejected, naming the cycle
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/mission_validation.cpp
  anchor: |2
          if (state[s] == 1) {
  replacement: |2
          if (false) {
