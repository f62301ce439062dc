rule: the start's 2-opt repeats its pass from every task until one applies nothing (a reversal can open a move the marks would not look at again)
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/enhanced_search.cpp
  anchor: |2
        } while (twoOpt(a, s.routes[a]) > 0);
  replacement: |2
        } while (twoOpt(a, s.routes[a]) < 0);
