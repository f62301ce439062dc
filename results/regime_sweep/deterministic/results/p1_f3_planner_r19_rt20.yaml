mission: problem_1
approach: planner
seed: 113019
makespan_ticks: 504
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 116, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_4, tick: 204, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 321, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 503}
  task_1: {agent: agent_1, tick: 252}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 195}
  task_4: {agent: agent_1, tick: 106}
  task_5: {agent: agent_1, tick: 293}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_3, tick: 294}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_5, tick: 169}
  task_11: {agent: agent_8, tick: 97}
  task_12: {agent: agent_2, tick: 107}
  task_13: {agent: agent_6, tick: 189}
  task_14: {agent: agent_7, tick: 361}
  task_15: {agent: agent_6, tick: 89}
  task_16: {agent: agent_8, tick: 443}
  task_17: {agent: agent_2, tick: 501}
  task_18: {agent: agent_7, tick: 107}
  task_19: {agent: agent_8, tick: 295}
  task_20: {agent: agent_9, tick: 397}
  task_21: {agent: agent_5, tick: 383}
  task_22: {agent: agent_6, tick: 282}
  task_23: {agent: agent_2, tick: 395}
  task_24: {agent: agent_8, tick: 377}
  task_25: {agent: agent_7, tick: 391}
  task_26: {agent: agent_3, tick: 445}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_2, tick: 312}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 500}
  task_32: {agent: agent_9, tick: 104}
  task_33: {agent: agent_6, tick: 452}
  task_34: {agent: agent_3, tick: 89}
  task_35: {agent: agent_3, tick: 358}
  task_36: {agent: agent_3, tick: 185}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_5, tick: 459}
  task_39: {agent: agent_2, tick: 194}
  task_40: {agent: agent_6, tick: 316}
  task_41: {agent: agent_2, tick: 450}
  task_42: {agent: agent_9, tick: 274}
  task_43: {agent: agent_7, tick: 275}
  task_44: {agent: agent_7, tick: 169}
  task_45: {agent: agent_3, tick: 503}
  task_46: {agent: agent_7, tick: 53}
  task_47: {agent: agent_9, tick: 461}
  task_48: {agent: agent_0, tick: 100}
  task_49: {agent: agent_8, tick: 74}
wall_time_s: 0.329868648
