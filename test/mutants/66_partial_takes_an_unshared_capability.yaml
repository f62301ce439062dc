rule: a partial failure takes only a capability another live agent has (the mission stays feasible)
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/world_book.cpp
  anchor: |2
          if (!tasks.empty() && othersCanTake(a, tasks)) candidates.emplace_back(a, static_cast<int>(c));
  replacement: |2
          if (!tasks.empty()) candidates.emplace_back(a, static_cast<int>(c));
