rule: a first-replies negotiator with nobody to ask does not wait for t_w
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/willingness.cpp
  anchor: |2
      if (policy == ReplyPolicy::First) return received > 0 || expected == 0;
  replacement: |2
      if (policy == ReplyPolicy::First) return received > 0;
