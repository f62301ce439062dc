rule: 'the fleet stand-in aborts as many goals in a row as Abort faults came while the robot had no goal'
tests:
- _ctest_glocal_fleet_gtest_glocal_fleet_test
edits:
- file: src/glocal_fleet/src/fleet_sim.cpp
  anchor: |2
          --r.aborts_due;
  replacement: |2
          r.aborts_due = 0;
