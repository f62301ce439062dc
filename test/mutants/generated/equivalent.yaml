# Generated mutants judged equivalent by hand (docs/testing.md, "Generated mutants"):
# id: why no test could tell the mutant from the original.
src/glocal_environment/include/glocal_environment/world_book.h:e6265e37:const:0: >-
  Completion's default tick is never used: its only construction (WorldBook::record) sets every field.
src/glocal_core/include/glocal_core/planning_problem.h:2398b010:const:0: >-
  task_in_progress is only ever tested as >= 0 (planning_problem.cpp); -2 and -1 both mean "none".
src/glocal_core/src/planning_problem.cpp:1f5be176:const:2: >-
  planning_index holds -1 or an index, so ps < -1 is never true where ps < 0 was; ps = -1 only for a
  successor done or in progress, which execution allows only once its predecessor is completed, and
  then completed[t] skips the pair as before.
src/glocal_core/src/precedence.cpp:3f8c64ed:const:2: >-
  The singleton fast path: without it the walk reaches only the task itself and returns the same
  one-task unit, or none when it is completed.
src/glocal_agent/include/glocal_agent/agent_node.h:6ab1c9bd:const:0: >-
  last_world_tick_ only means "no world state yet" below 0: it is compared with ticks >= 0 (<=, >),
  for which -2 and -1 give the same answers.
src/glocal_core/include/glocal_core/planning_problem.h:78307522:const:0: >-
  fixed_task is only ever tested as >= 0 (plan.cpp); -2 and -1 both mean "none".
src/glocal_planner/src/chromosome.cpp:fb73233b:const:1: >-
  isValidChromosome returns before the loop unless the first gene is an agent, and that gene sets
  owner; its initial value is never read.
src/glocal_planner/src/glocal_check_main.cpp:34db4ab0:delete:2: >-
  std::stoi writes `used` only when it returns, so in the catch `used` still holds its initial 0.
src/glocal_planner/src/enhanced_planner.cpp:c888157d:const:4: >-
  The deadline is still looked at every 16th iteration, one iteration later in each block: a time
  limit ends the search at most one iteration later, which no deterministic test can observe.
src/glocal_core/src/number_format.cpp:dcdebef5:const:3: >-
  %g drops trailing zeros: a value that reads back from one significant digit prints the same
  with two, so starting the search at two digits finds the same shortest text.
src/glocal_viz/include/glocal_viz/mission_view.h:3ce93a9b:const:5: >-
  Rgba's default is never drawn: every marker MissionView makes sets its colour (tasks, agents,
  crosses, labels, routes, arrows, the two status lines).
src/glocal_core/src/precedence.cpp:29ba37a8:const:0: >-
  number[] marks an unnumbered group by any negative value: it is only tested as < 0 and then overwritten.
src/glocal_agent/src/route_executor.cpp:8c8a36d4:delete:0: >-
  After this break the route still holds the task being worked on, so the depot drive, the only later reader of budget, does not run.
src/glocal_agent/src/agent_node.cpp:f6c0cf81:const:1: >-
  The clock sends the next tick only when every report of the last is in (the tick barrier),
  so an agent never has more than one tick queued: a queue of 3 drops nothing that 4 would keep.
src/glocal_environment/src/environment_node.cpp:3760e8c3:const:0: >-
  A longer queue only keeps more: it drops nothing the queue of 4 n keeps, and the referee takes
  a state once whatever number of copies arrive.
src/glocal_agent/src/plan_watch.cpp:24c44659:rel:0: >-
  At now == deadline exactly the wait that follows returns at once (its end is the deadline), so
  `>` only adds one probe of the planner before the next pass returns TimedOut: the same outcome,
  at the same time.
