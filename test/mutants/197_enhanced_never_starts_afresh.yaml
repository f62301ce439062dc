rule: enhanced mode starts afresh from a new greedy insertion the third time in a row it would go back to its best (berlin52 with 3 salesmen leaves its basin only so; its quality is recorded)
tests:
- glocal_planner_enhanced_quality
edits:
- file: src/glocal_planner/src/enhanced_planner.cpp
  anchor: |2
            current = search.initial();
  replacement: |2
            current = best;
