rule: a route ends at the nearest destination depot
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/route_time.cpp
  anchor: |2
      for (const Vec2& d : mission.depots) nearest = std::min(nearest, travelDistance(mission.travel(), from, d));
  replacement: |2
      nearest = travelDistance(mission.travel(), from, mission.depots.front());
