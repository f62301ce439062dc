rule: a path on a grid map never cuts a blocked cell's corner (a diagonal step needs both cells beside it free)
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/grid_paths.cpp
  anchor: |2
            if (diag && (!map.free({c.col + dc, c.row}) || !map.free({c.col, c.row + dr}))) continue;
  replacement: |2
            (void)diag;
