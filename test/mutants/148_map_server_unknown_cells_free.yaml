rule: a map_server cell is free only below free_thresh (unknown cells are not free)
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/grid_map_server.cpp
  anchor: |2
          map.blocked[map.index({col, map.height - 1 - r})] = !(occupancy < free);
  replacement: |2
          map.blocked[map.index({col, map.height - 1 - r})] = occupancy > occupied;
