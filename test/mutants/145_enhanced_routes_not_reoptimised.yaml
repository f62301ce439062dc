rule: enhanced mode re-optimises every route a ruin-and-recreate step changed (its quality is recorded)
tests:
- glocal_planner_enhanced_quality
edits:
- file: src/glocal_planner/src/enhanced_search.cpp
  anchor: |2
        if (touched_[a]) twoOpt(a, s.routes[a]);
  replacement: |2
        if (touched_[a] && a < 0) twoOpt(a, s.routes[a]);
