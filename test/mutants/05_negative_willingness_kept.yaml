rule: 'section IV.C: replies with negative willingness are ignored'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/willingness.cpp
  anchor: |2
        if (r.willingness < 0.0) continue;
  replacement: |2
        if (r.willingness < -1.0) continue;
