rule: after a ruin, enhanced mode's 2-opt looks from the tasks next to each removed one (their edges changed; its quality is recorded)
tests:
- glocal_planner_enhanced_quality
edits:
- file: src/glocal_planner/src/enhanced_search.cpp
  anchor: |2
          if (k > 0 && !removed_mark_[r[k - 1]]) marked_[r[k - 1]] = 1;
  replacement: |2
          (void)k;
- file: src/glocal_planner/src/enhanced_search.cpp
  anchor: |2
          if (k + 1 < r.size() && !removed_mark_[r[k + 1]]) marked_[r[k + 1]] = 1;
  replacement: |2
          (void)k;
