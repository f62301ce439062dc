mission: fallback
approach: glocal
seed: 3
makespan_ticks: 297
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 42, repaired_by: planner, cause: injected, kind: full, tasks: [task_13, task_2, task_7, task_11, task_10, task_14]}
replans: {planner: 1, agents: 0}
replan_intervals:
  - {requested_tick: 42, effective_tick: 47}
tasks: {total: 16, completed: 16, executions: 16}
completions:
  task_0: {agent: agent_0, tick: 92, travel_start_tick: 69, work_start_tick: 82}
  task_1: {agent: agent_0, tick: 193, travel_start_tick: 172, work_start_tick: 183}
  task_2: {agent: agent_0, tick: 282, travel_start_tick: 248, work_start_tick: 272}
  task_3: {agent: agent_0, tick: 172, travel_start_tick: 150, work_start_tick: 162}
  task_4: {agent: agent_1, tick: 29, travel_start_tick: 15, work_start_tick: 19}
  task_5: {agent: agent_1, tick: 15, travel_start_tick: 0, work_start_tick: 5}
  task_6: {agent: agent_0, tick: 223, travel_start_tick: 211, work_start_tick: 213}
  task_7: {agent: agent_0, tick: 133, travel_start_tick: 117, work_start_tick: 123}
  task_8: {agent: agent_0, tick: 248, travel_start_tick: 223, work_start_tick: 238}
  task_9: {agent: agent_0, tick: 211, travel_start_tick: 193, work_start_tick: 201}
  task_10: {agent: agent_0, tick: 117, travel_start_tick: 92, work_start_tick: 107}
  task_11: {agent: agent_0, tick: 150, travel_start_tick: 133, work_start_tick: 140}
  task_12: {agent: agent_0, tick: 20, travel_start_tick: 0, work_start_tick: 10}
  task_13: {agent: agent_0, tick: 296, travel_start_tick: 282, work_start_tick: 286}
  task_14: {agent: agent_0, tick: 69, travel_start_tick: 47, work_start_tick: 59}
  task_15: {agent: agent_0, tick: 43, travel_start_tick: 20, work_start_tick: 33}
wall_time_s: 2.755325972
