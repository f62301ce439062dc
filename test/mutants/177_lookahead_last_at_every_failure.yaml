rule: 'replan_strategy lookahead_last: the lookahead decides only at the last failure of the run, the latency rule before it'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/include/glocal_agent/repair_strategy.h
  anchor: |2
      bool wantsLookahead(const RepairForecast& f) const override { return f.failures_so_far >= failures_; }
  replacement: |2
      bool wantsLookahead(const RepairForecast&) const override { return true; }
