rule: a MovingAI map's first row is the map's top row
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/grid_map.cpp
  anchor: |2
        const int row = map.height - 1 - r;  // the file's first row is the top
  replacement: |2
        const int row = r;
