rule: the tasks a partial failure leaves are whole units
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/world_book.cpp
  anchor: |2
        if (!done[task] && (glocal::unitNeeds(mission_, glocal::pendingUnit(groups_, task, done)) & bit)) tasks.push_back(task);
  replacement: |2
        if (!done[task] && (mission_.tasks[task].capability == capability && bit)) tasks.push_back(task);
