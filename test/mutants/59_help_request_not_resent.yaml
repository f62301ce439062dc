rule: under message loss an unanswered help request is sent again
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/reply_collector.cpp
  anchor: |2
        resend();  // the request or some replies were lost: ask again
  replacement: |2
        // resend();  // the request or some replies were lost: ask again
