rule: with depots the makespan counts the last arrival
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/world_book.cpp
  anchor: |2
            last = std::max(last, *arrival_[a]);
  replacement: |2
            (void)last;
