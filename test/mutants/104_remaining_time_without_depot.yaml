rule: m_D includes the drive to the depot
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/route_time.cpp
  anchor: |2
      if (!mission.depots.empty()) time += depotDistance_m(mission, at) / speed;
  replacement: |2
      (void)at;
