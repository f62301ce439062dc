rule: under message loss an agent sends its state again until the tick's world state shows it arrived
tests:
- glocal_fault_message_loss_5_percent_glocal
edits:
- file: src/glocal_agent/src/agent_node.cpp
  anchor: |2
          if (last_state_ && static_cast<long long>(last_state_->tick) > last_world_tick_ && !left_)
  replacement: |2
          if (false && last_state_ && static_cast<long long>(last_state_->tick) > last_world_tick_ && !left_)
