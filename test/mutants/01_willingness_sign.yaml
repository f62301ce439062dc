rule: 'eq. 4: an agent without the task''s capability is unwilling (w = -1)'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/willingness.cpp
  anchor: |2
      return glocal::canDo(capabilities, task_capability) ? std::clamp(disposition, -1.0, 1.0) : -1.0;
  replacement: |2
      return glocal::canDo(capabilities, task_capability) ? std::clamp(disposition, -1.0, 1.0) : 1.0;
