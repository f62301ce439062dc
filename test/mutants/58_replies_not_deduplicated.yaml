rule: a responder answering a re-sent help request twice counts once
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/reply_collector.cpp
  anchor: |2
          if (r.agent == reply.agent) {
  replacement: |2
          if (false) {
