rule: 'a completed task links nothing: units follow the pairs between uncompleted tasks'
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/precedence.cpp
  anchor: |2
          if (!completed.at(u)) stack.push_back(u);  // a completed task links nothing
  replacement: |2
          stack.push_back(u);
