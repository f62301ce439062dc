mission: problem_1
approach: planner
seed: 112029
makespan_ticks: 438
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 206, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 264, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_3, tick: 378}
  task_1: {agent: agent_0, tick: 247}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 419}
  task_4: {agent: agent_5, tick: 247}
  task_5: {agent: agent_1, tick: 169}
  task_6: {agent: agent_5, tick: 192}
  task_7: {agent: agent_3, tick: 100}
  task_8: {agent: agent_3, tick: 327}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_2, tick: 88}
  task_11: {agent: agent_8, tick: 255}
  task_12: {agent: agent_3, tick: 162}
  task_13: {agent: agent_2, tick: 190}
  task_14: {agent: agent_7, tick: 407}
  task_15: {agent: agent_8, tick: 112}
  task_16: {agent: agent_6, tick: 106}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 83}
  task_19: {agent: agent_7, tick: 334}
  task_20: {agent: agent_9, tick: 355}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_2, tick: 147}
  task_23: {agent: agent_6, tick: 414}
  task_24: {agent: agent_5, tick: 157}
  task_25: {agent: agent_7, tick: 437}
  task_26: {agent: agent_1, tick: 380}
  task_27: {agent: agent_2, tick: 339}
  task_28: {agent: agent_6, tick: 375}
  task_29: {agent: agent_0, tick: 74}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_5, tick: 326}
  task_32: {agent: agent_0, tick: 350}
  task_33: {agent: agent_5, tick: 431}
  task_34: {agent: agent_2, tick: 376}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 104}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 139}
  task_39: {agent: agent_9, tick: 255}
  task_40: {agent: agent_6, tick: 78}
  task_41: {agent: agent_2, tick: 432}
  task_42: {agent: agent_9, tick: 405}
  task_43: {agent: agent_8, tick: 181}
  task_44: {agent: agent_8, tick: 41}
  task_45: {agent: agent_8, tick: 409}
  task_46: {agent: agent_3, tick: 430}
  task_47: {agent: agent_0, tick: 124}
  task_48: {agent: agent_4, tick: 340}
  task_49: {agent: agent_8, tick: 306}
wall_time_s: 0.245228401
