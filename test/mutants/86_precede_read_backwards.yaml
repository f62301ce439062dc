rule: ECTSP Precede names the city visited after this one
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/ectsp.cpp
  anchor: |2
        m.tasks[city_index.at(static_cast<long>(row->values[0]))].before.push_back(it->second);
  replacement: |2
        m.tasks[it->second].before.push_back(city_index.at(static_cast<long>(row->values[0])));
