mission: problem_1
approach: adaptive
seed: 112014
makespan_ticks: 382
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 161, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_5, tick: 270, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 1, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 173}
  task_1: {agent: agent_4, tick: 201}
  task_2: {agent: agent_2, tick: 344}
  task_3: {agent: agent_1, tick: 170}
  task_4: {agent: agent_6, tick: 91}
  task_5: {agent: agent_6, tick: 339}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_2, tick: 95}
  task_8: {agent: agent_6, tick: 169}
  task_9: {agent: agent_3, tick: 141}
  task_10: {agent: agent_5, tick: 295}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_6, tick: 217}
  task_13: {agent: agent_5, tick: 176}
  task_14: {agent: agent_5, tick: 207}
  task_15: {agent: agent_7, tick: 155}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_0, tick: 176}
  task_18: {agent: agent_3, tick: 188}
  task_19: {agent: agent_8, tick: 229}
  task_20: {agent: agent_9, tick: 178}
  task_21: {agent: agent_3, tick: 250}
  task_22: {agent: agent_5, tick: 266}
  task_23: {agent: agent_1, tick: 296}
  task_24: {agent: agent_8, tick: 157}
  task_25: {agent: agent_8, tick: 381}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 218}
  task_28: {agent: agent_1, tick: 248}
  task_29: {agent: agent_1, tick: 88}
  task_30: {agent: agent_0, tick: 86}
  task_31: {agent: agent_8, tick: 57}
  task_32: {agent: agent_6, tick: 69}
  task_33: {agent: agent_3, tick: 363}
  task_34: {agent: agent_3, tick: 58}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_2, tick: 148}
  task_37: {agent: agent_5, tick: 124}
  task_38: {agent: agent_4, tick: 264}
  task_39: {agent: agent_9, tick: 97}
  task_40: {agent: agent_0, tick: 230}
  task_41: {agent: agent_2, tick: 262}
  task_42: {agent: agent_9, tick: 229}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_7, tick: 240}
  task_45: {agent: agent_7, tick: 356}
  task_46: {agent: agent_3, tick: 314}
  task_47: {agent: agent_0, tick: 344}
  task_48: {agent: agent_4, tick: 118}
  task_49: {agent: agent_7, tick: 197}
wall_time_s: 0.170248699
