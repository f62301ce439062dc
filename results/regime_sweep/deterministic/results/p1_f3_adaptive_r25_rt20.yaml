mission: problem_1
approach: adaptive
seed: 113025
makespan_ticks: 462
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 97, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 264, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_4, tick: 372, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 1, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 366}
  task_1: {agent: agent_1, tick: 298}
  task_2: {agent: agent_2, tick: 253}
  task_3: {agent: agent_1, tick: 202}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_4, tick: 161}
  task_6: {agent: agent_5, tick: 172}
  task_7: {agent: agent_4, tick: 269}
  task_8: {agent: agent_2, tick: 160}
  task_9: {agent: agent_6, tick: 83}
  task_10: {agent: agent_5, tick: 273}
  task_11: {agent: agent_7, tick: 47}
  task_12: {agent: agent_2, tick: 209}
  task_13: {agent: agent_4, tick: 370}
  task_14: {agent: agent_8, tick: 87}
  task_15: {agent: agent_8, tick: 342}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_9, tick: 311}
  task_18: {agent: agent_8, tick: 461}
  task_19: {agent: agent_7, tick: 321}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_2, tick: 329}
  task_22: {agent: agent_5, tick: 252}
  task_23: {agent: agent_1, tick: 452}
  task_24: {agent: agent_5, tick: 373}
  task_25: {agent: agent_8, tick: 135}
  task_26: {agent: agent_1, tick: 361}
  task_27: {agent: agent_6, tick: 233}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_7, tick: 79}
  task_32: {agent: agent_9, tick: 228}
  task_33: {agent: agent_2, tick: 376}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 334}
  task_36: {agent: agent_4, tick: 322}
  task_37: {agent: agent_0, tick: 213}
  task_38: {agent: agent_0, tick: 76}
  task_39: {agent: agent_0, tick: 306}
  task_40: {agent: agent_9, tick: 365}
  task_41: {agent: agent_6, tick: 185}
  task_42: {agent: agent_9, tick: 151}
  task_43: {agent: agent_8, tick: 247}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 241}
  task_46: {agent: agent_8, tick: 406}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_1, tick: 278}
  task_49: {agent: agent_7, tick: 139}
wall_time_s: 0.182860264
