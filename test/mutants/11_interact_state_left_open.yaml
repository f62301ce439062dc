rule: every negotiation path leaves the interact state
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/negotiator.cpp
  anchor: |2
      port_.negotiationEnded();  // on every path, so the state machine never stays in interact
  replacement: |2
      if (!replies_.stopped()) port_.negotiationEnded();  // on every path, so the state machine never stays in interact
