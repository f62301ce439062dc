rule: 'eq. 2: utility is 1/d, not d'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/willingness.cpp
  anchor: |2
      return 1.0 / std::max(d, kMinUtilityDistance_m);
  replacement: |2
      return std::max(d, kMinUtilityDistance_m);
