mission: problem_1
approach: planner
seed: 112028
makespan_ticks: 401
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 101, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 260, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 162}
  task_1: {agent: agent_4, tick: 261}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_0, tick: 243}
  task_4: {agent: agent_6, tick: 214}
  task_5: {agent: agent_4, tick: 100}
  task_6: {agent: agent_6, tick: 305}
  task_7: {agent: agent_1, tick: 334}
  task_8: {agent: agent_2, tick: 216}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_8, tick: 325}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 163}
  task_14: {agent: agent_8, tick: 140}
  task_15: {agent: agent_6, tick: 206}
  task_16: {agent: agent_8, tick: 81}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 258}
  task_19: {agent: agent_7, tick: 398}
  task_20: {agent: agent_9, tick: 229}
  task_21: {agent: agent_2, tick: 312}
  task_22: {agent: agent_3, tick: 181}
  task_23: {agent: agent_3, tick: 394}
  task_24: {agent: agent_7, tick: 327}
  task_25: {agent: agent_3, tick: 102}
  task_26: {agent: agent_4, tick: 240}
  task_27: {agent: agent_3, tick: 318}
  task_28: {agent: agent_0, tick: 84}
  task_29: {agent: agent_4, tick: 397}
  task_30: {agent: agent_6, tick: 236}
  task_31: {agent: agent_8, tick: 357}
  task_32: {agent: agent_0, tick: 166}
  task_33: {agent: agent_2, tick: 359}
  task_34: {agent: agent_3, tick: 255}
  task_35: {agent: agent_6, tick: 334}
  task_36: {agent: agent_1, tick: 208}
  task_37: {agent: agent_1, tick: 258}
  task_38: {agent: agent_4, tick: 332}
  task_39: {agent: agent_6, tick: 400}
  task_40: {agent: agent_2, tick: 116}
  task_41: {agent: agent_3, tick: 363}
  task_42: {agent: agent_0, tick: 342}
  task_43: {agent: agent_7, tick: 162}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 233}
  task_46: {agent: agent_6, tick: 65}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.248577651
