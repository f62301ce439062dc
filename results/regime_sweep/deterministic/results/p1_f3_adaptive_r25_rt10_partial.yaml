mission: problem_1
approach: adaptive
seed: 113025
makespan_ticks: 528
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 97, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_5, tick: 262, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 306, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 189}
  task_1: {agent: agent_2, tick: 172}
  task_2: {agent: agent_2, tick: 503}
  task_3: {agent: agent_4, tick: 377}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_5, tick: 228}
  task_6: {agent: agent_6, tick: 388}
  task_7: {agent: agent_1, tick: 251}
  task_8: {agent: agent_2, tick: 150}
  task_9: {agent: agent_6, tick: 83}
  task_10: {agent: agent_3, tick: 283}
  task_11: {agent: agent_7, tick: 47}
  task_12: {agent: agent_3, tick: 387}
  task_13: {agent: agent_3, tick: 188}
  task_14: {agent: agent_8, tick: 87}
  task_15: {agent: agent_7, tick: 210}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 230}
  task_18: {agent: agent_8, tick: 461}
  task_19: {agent: agent_7, tick: 405}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_3, tick: 481}
  task_22: {agent: agent_3, tick: 249}
  task_23: {agent: agent_4, tick: 453}
  task_24: {agent: agent_8, tick: 219}
  task_25: {agent: agent_8, tick: 125}
  task_26: {agent: agent_4, tick: 244}
  task_27: {agent: agent_6, tick: 480}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_7, tick: 79}
  task_32: {agent: agent_9, tick: 378}
  task_33: {agent: agent_3, tick: 527}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 227}
  task_36: {agent: agent_1, tick: 174}
  task_37: {agent: agent_6, tick: 182}
  task_38: {agent: agent_0, tick: 76}
  task_39: {agent: agent_2, tick: 441}
  task_40: {agent: agent_9, tick: 213}
  task_41: {agent: agent_6, tick: 524}
  task_42: {agent: agent_9, tick: 141}
  task_43: {agent: agent_8, tick: 386}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_5, tick: 406}
  task_46: {agent: agent_8, tick: 504}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 182}
  task_49: {agent: agent_7, tick: 129}
wall_time_s: 0.399582402
