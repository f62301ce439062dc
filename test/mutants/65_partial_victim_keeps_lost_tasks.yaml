rule: a partially failed agent drops the tasks needing the capability it lost
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
- research__approach_glocal__failure_kind_partial
edits:
- file: src/glocal_agent/src/agent_core.cpp
  anchor: |2
      executor_.dropCompleted(drop);  // drops the marked tasks, as it does completed ones
  replacement: ""
