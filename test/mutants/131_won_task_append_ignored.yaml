rule: with agent/won_task_insertion append, a won task joins the end of the winner's route (the ablation is what it says)
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/agent_core.cpp
  anchor: |2
      for (int task : won_) executor_.take(unitOf(task), rules_.insertion);
  replacement: |2
      for (int task : won_) executor_.take(unitOf(task), glocal::WonTaskInsertion::Cheapest);
