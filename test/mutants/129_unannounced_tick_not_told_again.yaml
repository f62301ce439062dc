rule: a respawned environment announces again, from its notices, a closed tick whose notice round its predecessor died in
tests:
- glocal_fault_environment_crash_during_notices
edits:
- file: src/glocal_environment/src/environment_node_faults.cpp
  anchor: |2
      std::optional<TickOutcome> last = std::exchange(journal_->resumed.unannounced, std::nullopt);
  replacement: |2
      std::optional<TickOutcome> last;
