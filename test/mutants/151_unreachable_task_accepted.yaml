rule: 'a task no robot can drive to on the map makes the mission infeasible, refused before launch'
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/mission_map.cpp
  anchor: |2
        if (map.region(p.at) == map.region(first.at)) continue;
  replacement: |2
        if (map.region(p.at) >= 0) continue;
