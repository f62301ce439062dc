mission: problem_1
approach: planner
seed: 113020
makespan_ticks: 490
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 76, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 208, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 275, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 338}
  task_1: {agent: agent_0, tick: 457}
  task_2: {agent: agent_0, tick: 133}
  task_3: {agent: agent_4, tick: 191}
  task_4: {agent: agent_1, tick: 240}
  task_5: {agent: agent_0, tick: 425}
  task_6: {agent: agent_5, tick: 350}
  task_7: {agent: agent_6, tick: 428}
  task_8: {agent: agent_3, tick: 305}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_5, tick: 135}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_4, tick: 487}
  task_14: {agent: agent_5, tick: 172}
  task_15: {agent: agent_7, tick: 373}
  task_16: {agent: agent_5, tick: 248}
  task_17: {agent: agent_9, tick: 432}
  task_18: {agent: agent_3, tick: 470}
  task_19: {agent: agent_5, tick: 489}
  task_20: {agent: agent_9, tick: 316}
  task_21: {agent: agent_3, tick: 140}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_6, tick: 312}
  task_24: {agent: agent_5, tick: 418}
  task_25: {agent: agent_6, tick: 489}
  task_26: {agent: agent_3, tick: 373}
  task_27: {agent: agent_6, tick: 210}
  task_28: {agent: agent_1, tick: 166}
  task_29: {agent: agent_1, tick: 88}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_7, tick: 459}
  task_32: {agent: agent_9, tick: 195}
  task_33: {agent: agent_3, tick: 186}
  task_34: {agent: agent_6, tick: 155}
  task_35: {agent: agent_5, tick: 380}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_4, tick: 435}
  task_38: {agent: agent_0, tick: 395}
  task_39: {agent: agent_0, tick: 278}
  task_40: {agent: agent_0, tick: 80}
  task_41: {agent: agent_6, tick: 254}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 169}
  task_44: {agent: agent_3, tick: 421}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_3, tick: 221}
  task_47: {agent: agent_9, tick: 114}
  task_48: {agent: agent_4, tick: 350}
  task_49: {agent: agent_7, tick: 415}
wall_time_s: 0.378244224
