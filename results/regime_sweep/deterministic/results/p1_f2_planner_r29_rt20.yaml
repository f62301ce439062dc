mission: problem_1
approach: planner
seed: 112029
makespan_ticks: 433
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 206, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 286, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_6, tick: 277}
  task_1: {agent: agent_1, tick: 286}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 285}
  task_4: {agent: agent_1, tick: 240}
  task_5: {agent: agent_1, tick: 169}
  task_6: {agent: agent_5, tick: 192}
  task_7: {agent: agent_3, tick: 100}
  task_8: {agent: agent_3, tick: 269}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_2, tick: 88}
  task_11: {agent: agent_5, tick: 416}
  task_12: {agent: agent_3, tick: 162}
  task_13: {agent: agent_2, tick: 190}
  task_14: {agent: agent_7, tick: 410}
  task_15: {agent: agent_8, tick: 112}
  task_16: {agent: agent_6, tick: 106}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 83}
  task_19: {agent: agent_7, tick: 276}
  task_20: {agent: agent_9, tick: 378}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_2, tick: 147}
  task_23: {agent: agent_4, tick: 422}
  task_24: {agent: agent_5, tick: 157}
  task_25: {agent: agent_7, tick: 374}
  task_26: {agent: agent_0, tick: 281}
  task_27: {agent: agent_2, tick: 351}
  task_28: {agent: agent_4, tick: 382}
  task_29: {agent: agent_0, tick: 74}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_5, tick: 344}
  task_32: {agent: agent_0, tick: 432}
  task_33: {agent: agent_3, tick: 371}
  task_34: {agent: agent_2, tick: 273}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 104}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 139}
  task_39: {agent: agent_9, tick: 432}
  task_40: {agent: agent_6, tick: 78}
  task_41: {agent: agent_5, tick: 388}
  task_42: {agent: agent_0, tick: 356}
  task_43: {agent: agent_8, tick: 181}
  task_44: {agent: agent_8, tick: 41}
  task_45: {agent: agent_6, tick: 341}
  task_46: {agent: agent_3, tick: 406}
  task_47: {agent: agent_0, tick: 124}
  task_48: {agent: agent_6, tick: 424}
  task_49: {agent: agent_5, tick: 282}
wall_time_s: 0.234065661
