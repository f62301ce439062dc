rule: a tie goes to the smaller agent name, whatever the reply order
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/willingness.cpp
  anchor: |2
        if (!best || r.value() > best->value() || (r.value() == best->value() && r.agent < best->agent)) best = r;
  replacement: |2
        if (!best || r.value() > best->value() || (r.value() == best->value() && r.agent > best->agent)) best = r;
