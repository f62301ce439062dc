rule: 'a robot''s route (nav_msgs/Path) follows the free path it drives on the map'
tests:
- _ctest_glocal_system_tests_rostest_map.test
edits:
- file: src/glocal_core/src/travel.cpp
  anchor: |2
      if (map) return map->waypoints(from, to);
  replacement: |2
      (void)map;
