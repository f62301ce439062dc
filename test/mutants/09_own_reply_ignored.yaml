rule: the negotiator is itself a candidate when capable
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/negotiator.cpp
  anchor: |2
      candidates.push_back(own);  // itself a candidate when capable (chooseWinner drops it otherwise)
  replacement: |2
      (void)own;  // itself a candidate when capable (chooseWinner drops it otherwise)
