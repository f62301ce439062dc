rule: 'in wall time a negotiation round stays open (locks, classification) until every agent told reported it over'
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
      const bool round_over = !roundOpen();
  replacement: |2
      const bool round_over = true;
