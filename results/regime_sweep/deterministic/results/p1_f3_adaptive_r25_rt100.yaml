mission: problem_1
approach: adaptive
seed: 113025
makespan_ticks: 530
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 97, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_5, tick: 369, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_2, tick: 412, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 120}
  task_1: {agent: agent_4, tick: 253}
  task_2: {agent: agent_9, tick: 212}
  task_3: {agent: agent_4, tick: 158}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_4, tick: 293}
  task_6: {agent: agent_2, tick: 290}
  task_7: {agent: agent_0, tick: 220}
  task_8: {agent: agent_2, tick: 125}
  task_9: {agent: agent_6, tick: 83}
  task_10: {agent: agent_2, tick: 391}
  task_11: {agent: agent_7, tick: 47}
  task_12: {agent: agent_6, tick: 529}
  task_13: {agent: agent_0, tick: 272}
  task_14: {agent: agent_8, tick: 87}
  task_15: {agent: agent_5, tick: 124}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_6, tick: 265}
  task_18: {agent: agent_5, tick: 185}
  task_19: {agent: agent_8, tick: 233}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_2, tick: 205}
  task_22: {agent: agent_2, tick: 370}
  task_23: {agent: agent_6, tick: 282}
  task_24: {agent: agent_7, tick: 214}
  task_25: {agent: agent_8, tick: 117}
  task_26: {agent: agent_1, tick: 172}
  task_27: {agent: agent_6, tick: 171}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_7, tick: 79}
  task_32: {agent: agent_9, tick: 188}
  task_33: {agent: agent_5, tick: 232}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 348}
  task_36: {agent: agent_1, tick: 291}
  task_37: {agent: agent_1, tick: 251}
  task_38: {agent: agent_0, tick: 76}
  task_39: {agent: agent_9, tick: 294}
  task_40: {agent: agent_0, tick: 295}
  task_41: {agent: agent_6, tick: 215}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_7, tick: 284}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_8, tick: 430}
  task_46: {agent: agent_5, tick: 266}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 233}
  task_49: {agent: agent_7, tick: 121}
wall_time_s: 0.101432333
