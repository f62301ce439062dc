rule: under message loss the environment sends the latest world state again
tests:
- glocal_fault_message_loss_5_percent_glocal
edits:
- file: src/glocal_environment/src/environment_node.cpp
  anchor: |2
          if (last_world_ && !session_->finished()) world_pub_.publish(*last_world_);
  replacement: |2
          if (false && last_world_ && !session_->finished()) world_pub_.publish(*last_world_);
