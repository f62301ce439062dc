mission: problem_1
approach: planner
seed: 112017
makespan_ticks: 466
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 179, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 409}
  task_1: {agent: agent_4, tick: 314}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_4, tick: 276}
  task_4: {agent: agent_6, tick: 271}
  task_5: {agent: agent_5, tick: 158}
  task_6: {agent: agent_5, tick: 375}
  task_7: {agent: agent_1, tick: 359}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_3, tick: 321}
  task_10: {agent: agent_6, tick: 429}
  task_11: {agent: agent_3, tick: 269}
  task_12: {agent: agent_5, tick: 325}
  task_13: {agent: agent_4, tick: 405}
  task_14: {agent: agent_6, tick: 401}
  task_15: {agent: agent_6, tick: 263}
  task_16: {agent: agent_3, tick: 219}
  task_17: {agent: agent_9, tick: 424}
  task_18: {agent: agent_3, tick: 367}
  task_19: {agent: agent_8, tick: 405}
  task_20: {agent: agent_0, tick: 363}
  task_21: {agent: agent_5, tick: 239}
  task_22: {agent: agent_5, tick: 454}
  task_23: {agent: agent_1, tick: 437}
  task_24: {agent: agent_8, tick: 334}
  task_25: {agent: agent_6, tick: 462}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 139}
  task_28: {agent: agent_4, tick: 161}
  task_29: {agent: agent_1, tick: 241}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 161}
  task_32: {agent: agent_0, tick: 268}
  task_33: {agent: agent_3, tick: 414}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 449}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 155}
  task_39: {agent: agent_0, tick: 463}
  task_40: {agent: agent_9, tick: 340}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 141}
  task_43: {agent: agent_8, tick: 278}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 465}
  task_46: {agent: agent_3, tick: 449}
  task_47: {agent: agent_9, tick: 252}
  task_48: {agent: agent_0, tick: 154}
  task_49: {agent: agent_6, tick: 315}
wall_time_s: 0.454497157
