rule: a group bound to an agent's task in progress goes to that agent only
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_core/include/glocal_core/precedence.h
  anchor: |2
        return (problem.agents[a].capabilities & needs[g]) == needs[g] && (pinned[g] < 0 || pinned[g] == a);
  replacement: |2
        return (problem.agents[a].capabilities & needs[g]) == needs[g];
