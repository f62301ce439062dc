rule: with agent/reply_state live, a reply sees the tasks its agent won earlier in the round
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/agent_core.cpp
  anchor: |2
        for (int won : won_) {
  replacement: |2
        for (int won : std::vector<int>{}) {
