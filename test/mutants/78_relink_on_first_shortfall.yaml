rule: 'a link still being negotiated is not missing: a subscription is made anew only when short in two checks in a row'
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/include/glocal_core/relink_rule.h
  anchor: |2
        const bool due = short_now && short_before_;
  replacement: |2
        const bool due = short_now;
