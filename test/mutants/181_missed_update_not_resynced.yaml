rule: an agent that missed a world update asks for a keyframe (world_resync), at once and again while a tick waits for it; it cannot go on without one
tests:
- _ctest_glocal_agent_rostest_test_world_follower.test
edits:
- file: src/glocal_agent/src/agent_node_world.cpp
  anchor: |2
      resync_pub_.publish(ask);
  replacement: |2
      (void)ask;
