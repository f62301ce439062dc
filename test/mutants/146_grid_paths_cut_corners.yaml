rule: a path on a grid map never cuts a blocked cell's corner (a diagonal step needs both cells beside it free)
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/include/glocal_core/grid_paths.h
  anchor: |2
      return dc == 0 || dr == 0 || (map.free({from.col + dc, from.row}) && map.free({from.col, from.row + dr}));
  replacement: |2
      return true;
