rule: 'the timeline: a completion''s work starts at the first tick with work done on it, not when its travel began'
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/world_book.cpp
  anchor: |2
            c.work_start_tick = s.working_since.value_or(report.tick);
  replacement: |2
            c.work_start_tick = s.since;
