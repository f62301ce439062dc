rule: an agent that missed a world update asks for a keyframe (world_resync), or a lossy link stalls it for good
tests:
- glocal_fault_message_loss_5_percent_glocal
edits:
- file: src/glocal_agent/src/agent_node_world.cpp
  anchor: |2
        resync_pub_.publish(ask);
  replacement: |2
        (void)ask;
