rule: each failure in the result file records its kind and the capability lost
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/mission_result.cpp
  anchor: |2
      out << YAML::Key << "kind" << YAML::Value << name(f.kind);
  replacement: ""
