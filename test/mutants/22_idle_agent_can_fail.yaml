rule: only an executing agent fails
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/world_book.cpp
  anchor: |2
        if (!r || r->allocated.empty()) continue;
        if (othersCanTake(a, unfinished)) candidates.push_back(a);
  replacement: |2
        if (!r) continue;
        if (othersCanTake(a, unfinished)) candidates.push_back(a);
