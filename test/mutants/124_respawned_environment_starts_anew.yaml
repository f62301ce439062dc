rule: a respawned environment replays its journal and goes on from the state it had, instead of starting the mission again
tests:
- glocal_fault_environment_crash_mid_route
edits:
- file: src/glocal_environment/src/environment_node_journal.cpp
  anchor: |2
        journal->resumed = session.replay(journal->file->previous(), now_s);
  replacement: |2
        (void)now_s;
