mission: problem_1
approach: planner
seed: 113012
makespan_ticks: 578
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 131, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 298, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 404, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 122}
  task_1: {agent: agent_0, tick: 404}
  task_2: {agent: agent_2, tick: 258}
  task_3: {agent: agent_1, tick: 278}
  task_4: {agent: agent_1, tick: 188}
  task_5: {agent: agent_0, tick: 221}
  task_6: {agent: agent_3, tick: 262}
  task_7: {agent: agent_5, tick: 222}
  task_8: {agent: agent_2, tick: 222}
  task_9: {agent: agent_7, tick: 261}
  task_10: {agent: agent_5, tick: 96}
  task_11: {agent: agent_7, tick: 210}
  task_12: {agent: agent_3, tick: 372}
  task_13: {agent: agent_4, tick: 71}
  task_14: {agent: agent_3, tick: 92}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_5, tick: 275}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 365}
  task_19: {agent: agent_8, tick: 221}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_3, tick: 504}
  task_22: {agent: agent_6, tick: 387}
  task_23: {agent: agent_6, tick: 80}
  task_24: {agent: agent_3, tick: 209}
  task_25: {agent: agent_5, tick: 559}
  task_26: {agent: agent_0, tick: 506}
  task_27: {agent: agent_5, tick: 378}
  task_28: {agent: agent_1, tick: 127}
  task_29: {agent: agent_1, tick: 354}
  task_30: {agent: agent_9, tick: 247}
  task_31: {agent: agent_8, tick: 466}
  task_32: {agent: agent_9, tick: 218}
  task_33: {agent: agent_3, tick: 577}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 228}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_6, tick: 251}
  task_38: {agent: agent_0, tick: 277}
  task_39: {agent: agent_9, tick: 473}
  task_40: {agent: agent_6, tick: 268}
  task_41: {agent: agent_5, tick: 479}
  task_42: {agent: agent_0, tick: 381}
  task_43: {agent: agent_8, tick: 566}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_6, tick: 525}
  task_46: {agent: agent_3, tick: 529}
  task_47: {agent: agent_0, tick: 122}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.305659629
