rule: every key of a defaults file is required
tests:
- _ctest_glocal_core_gtest_glocal_core_test
- glocal_planner_cli
edits:
- file: src/glocal_core/src/run_config.cpp
  anchor: |2
          if (!seen.count(key)) fail(prefix + key, "", "required parameter is missing (a defaults file must set every key)");
  replacement: |2
          if (false && !seen.count(key)) fail(prefix + key, "", "required parameter is missing (a defaults file must set every key)");
