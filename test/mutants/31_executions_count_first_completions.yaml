rule: executions count every completion, repeats included
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
- mission_failures__approach_planner
edits:
- file: src/glocal_environment/src/world_book.cpp
  anchor: |2
        ++executions_;
  replacement: ""
