rule: 'section VI.B: while a re-plan is pending every agent drops its tasks and idles'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
- mission_failures__approach_planner
edits:
- file: src/glocal_agent/src/agent_core.cpp
  anchor: |2
        // While the planner works every agent drops its tasks and idles (paper section VI.B).
        executor_.clear();
  replacement: |2
        // While the planner works every agent drops its tasks and idles (paper section VI.B).
