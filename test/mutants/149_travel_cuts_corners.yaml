rule: 'on a map a diagonal move needs both cells beside it free (no corner cutting), for the travel model too'
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/grid_travel.cpp
  anchor: |2
      return map_.free(a) && map_.free(b) && map_.free({a.col, b.row}) && map_.free({b.col, a.row});
  replacement: |2
      return map_.free(a) && map_.free(b);
