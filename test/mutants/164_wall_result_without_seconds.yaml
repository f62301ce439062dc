rule: 'a wall-time result file gives the makespan in seconds'
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/mission_result.cpp
  anchor: |2
        out << YAML::Key << "makespan_s" << YAML::Value << glocal::shortestDouble(r.makespan_ticks * r.tick_s);
  replacement: |2
        out << YAML::Key << "makespan_s" << YAML::Value << glocal::shortestDouble(r.makespan_ticks * 1.0);
