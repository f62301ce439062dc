rule: enhanced mode now and then ends a move with the tail exchanges between the longest route and another (the partition a few reinserted tasks cannot change)
tests:
- glocal_planner_enhanced_quality
edits:
- file: src/glocal_planner/src/enhanced_search.cpp
  anchor: |2
    constexpr double kExchangeChance = 0.02;
  replacement: |2
    constexpr double kExchangeChance = 0.0;
