rule: replies use where the agent stands now (eqs. 2-3), not where it started
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/agent_core.cpp
  anchor: |2
      snapshot_position_ = executor_.position();
  replacement: |2
      snapshot_position_ = mission_.agents[self_].position;
