rule: 'the mission ends once: after the result no state, plan or departure changes it, and a second end writes nothing'
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/environment_session.cpp
  anchor: |2
        finished_ = true;
        result = referee_.result();
  replacement: |2
        result = referee_.result();
