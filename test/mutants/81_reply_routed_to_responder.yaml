rule: the relay delivers a willingness reply to the agent that asked, not to the one that answered
tests:
- _ctest_glocal_system_tests_rostest_local_repair.test
edits:
- file: src/glocal_environment/src/relay_node.cpp
  anchor: |2
      const auto to = reply_to_.find(reply->requester);
  replacement: |2
      const auto to = reply_to_.find(reply->responder);
