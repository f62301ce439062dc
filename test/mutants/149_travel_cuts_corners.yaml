rule: 'free regions on a map are joined only by free moves: two cells touching at a blocked corner are apart'
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/grid_travel.cpp
  anchor: |2
                if (!freeStep(map, c, dc, dr) || region[map.index(n)] >= 0) continue;
  replacement: |2
                if (!map.free(n) || region[map.index(n)] >= 0) continue;
