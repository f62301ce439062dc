rule: a winner that refuses assign_task fails the negotiation (planner fallback)
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/negotiator.cpp
  anchor: |2
          winner.reset();  // the winner refused (it broke meanwhile) or could not be reached
  replacement: |2
          summary.assigned.push_back(task);  // the winner refused (it broke meanwhile) or could not be reached
