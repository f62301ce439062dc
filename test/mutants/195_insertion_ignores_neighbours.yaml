rule: enhanced insertion of a task looks next to its nearest tasks on long routes, not only at the routes' ends (its quality is recorded)
tests:
- glocal_planner_enhanced_quality
edits:
- file: src/glocal_planner/src/enhanced_search.cpp
  anchor: |2
        if (s.routes[a].size() <= kWholeRoute) continue;  // scanned whole above
  replacement: |2
        continue;
