rule: reply_policy first stops at the first check that finds a reply
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/willingness.cpp
  anchor: |2
      if (policy == ReplyPolicy::First) return received > 0 || expected == 0;
  replacement: |2
      if (policy == ReplyPolicy::First) return received >= expected;
