rule: under message loss an agent sends its state again until the tick's world state shows it arrived
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
- glocal_fault_message_loss_5_percent_glocal
edits:
- file: src/glocal_agent/src/agent_session.cpp
  anchor: |2
      if (last_state_ && static_cast<long long>(last_state_->tick) > last_world_tick_ && !left_) return last_state_;
  replacement: |2
      if (false && last_state_ && static_cast<long long>(last_state_->tick) > last_world_tick_ && !left_) return last_state_;
