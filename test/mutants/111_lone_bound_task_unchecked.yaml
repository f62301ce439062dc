rule: a re-plan whose lone task is bound to an agent that cannot do it is infeasible (MissionError)
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/planning_problem.cpp
  anchor: |2
        if (groups.members[g].size() < 2 && groups.pinned[g] < 0) continue;  // a lone task: checked above
  replacement: |2
        if (groups.members[g].size() < 2) continue;  // a lone task: checked above
