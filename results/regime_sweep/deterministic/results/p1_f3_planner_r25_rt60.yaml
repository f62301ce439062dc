mission: problem_1
approach: planner
seed: 113025
makespan_ticks: 636
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 97, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 304, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 448, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 635}
  task_1: {agent: agent_1, tick: 585}
  task_2: {agent: agent_2, tick: 293}
  task_3: {agent: agent_1, tick: 242}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_4, tick: 201}
  task_6: {agent: agent_5, tick: 212}
  task_7: {agent: agent_4, tick: 580}
  task_8: {agent: agent_2, tick: 200}
  task_9: {agent: agent_6, tick: 83}
  task_10: {agent: agent_5, tick: 375}
  task_11: {agent: agent_7, tick: 47}
  task_12: {agent: agent_2, tick: 249}
  task_13: {agent: agent_4, tick: 633}
  task_14: {agent: agent_8, tick: 87}
  task_15: {agent: agent_7, tick: 567}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 573}
  task_18: {agent: agent_7, tick: 628}
  task_19: {agent: agent_8, tick: 560}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_5, tick: 597}
  task_22: {agent: agent_5, tick: 292}
  task_23: {agent: agent_0, tick: 589}
  task_24: {agent: agent_8, tick: 431}
  task_25: {agent: agent_8, tick: 175}
  task_26: {agent: agent_1, tick: 563}
  task_27: {agent: agent_6, tick: 273}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_7, tick: 79}
  task_32: {agent: agent_9, tick: 268}
  task_33: {agent: agent_2, tick: 426}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 437}
  task_36: {agent: agent_4, tick: 417}
  task_37: {agent: agent_0, tick: 253}
  task_38: {agent: agent_0, tick: 76}
  task_39: {agent: agent_9, tick: 544}
  task_40: {agent: agent_0, tick: 431}
  task_41: {agent: agent_6, tick: 225}
  task_42: {agent: agent_9, tick: 191}
  task_43: {agent: agent_8, tick: 287}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 281}
  task_46: {agent: agent_5, tick: 622}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_1, tick: 420}
  task_49: {agent: agent_7, tick: 179}
wall_time_s: 0.431940439
