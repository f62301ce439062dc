rule: while a tick waits for a world state the agent lacks, it asks for a keyframe again (a lost update or keyframe would stall lockstep for good)
tests:
- _ctest_glocal_agent_rostest_test_world_follower.test
edits:
- file: src/glocal_agent/src/agent_node_world.cpp
  anchor: |2
      if (held_tick_ < awaited_world_) retry_.start();
  replacement: |2
      if (held_tick_ < awaited_world_) retry_.stop();
