rule: a cached name look-up is checked against the item it points to (the mission's vectors may have changed)
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/include/glocal_core/mission.h
  anchor: |2
        auto hit = [&](int i) { return i >= 0 && static_cast<std::size_t>(i) < items.size() && items[i].name == name; };
  replacement: |2
        auto hit = [&](int i) { return i >= 0 && static_cast<std::size_t>(i) < items.size(); };
