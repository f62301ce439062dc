rule: 'a robot whose navigation could not reach a task replies unwilling to help requests for it'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/agent_core.cpp
  anchor: |2
        if (blocked_[member]) reply.willingness = -1.0;  // its navigation could not get there
  replacement: |2
        (void)member;
