rule: a tail exchange prices each moved stretch with its tasks' work, not only its travel
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/enhanced_tail_exchange.cpp
  anchor: |2
        time += edge(c, at, q->reversed ? hi : lo) + slowness * (along_[hi] - along_[lo]) + work_[hi] - work_[lo] +
                p_.tasks[lo].duration_s;
  replacement: |2
        time += edge(c, at, q->reversed ? hi : lo) + slowness * (along_[hi] - along_[lo]);
