rule: enhanced mode goes back to its best state after 10000 iterations without a new best (its quality is recorded)
tests:
- glocal_planner_enhanced_quality
edits:
- file: src/glocal_planner/src/enhanced_planner.cpp
  anchor: |2
            current = best;
  replacement: |2
            (void)best;
