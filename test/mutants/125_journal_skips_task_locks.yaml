rule: the journal holds every granted task lock, so a respawned environment knows who negotiates what
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/environment_session.cpp
  anchor: |2
      if (r.granted) {
        JournalEntry entry{JournalEntry::Kind::TaskLock};
  replacement: |2
      if (r.granted && false) {
        JournalEntry entry{JournalEntry::Kind::TaskLock};
