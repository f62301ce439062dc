mission: problem_1
approach: planner
seed: 111013
makespan_ticks: 367
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 130, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 318}
  task_1: {agent: agent_4, tick: 267}
  task_2: {agent: agent_2, tick: 243}
  task_3: {agent: agent_4, tick: 229}
  task_4: {agent: agent_0, tick: 340}
  task_5: {agent: agent_4, tick: 356}
  task_6: {agent: agent_6, tick: 172}
  task_7: {agent: agent_0, tick: 200}
  task_8: {agent: agent_6, tick: 250}
  task_9: {agent: agent_8, tick: 251}
  task_10: {agent: agent_5, tick: 366}
  task_11: {agent: agent_8, tick: 65}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_4, tick: 71}
  task_14: {agent: agent_6, tick: 337}
  task_15: {agent: agent_8, tick: 209}
  task_16: {agent: agent_5, tick: 256}
  task_17: {agent: agent_9, tick: 265}
  task_18: {agent: agent_8, tick: 298}
  task_19: {agent: agent_7, tick: 221}
  task_20: {agent: agent_0, tick: 296}
  task_21: {agent: agent_2, tick: 320}
  task_22: {agent: agent_5, tick: 344}
  task_23: {agent: agent_1, tick: 361}
  task_24: {agent: agent_7, tick: 278}
  task_25: {agent: agent_6, tick: 366}
  task_26: {agent: agent_2, tick: 217}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_2, tick: 359}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_9, tick: 361}
  task_33: {agent: agent_5, tick: 65}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 113}
  task_36: {agent: agent_3, tick: 176}
  task_37: {agent: agent_3, tick: 364}
  task_38: {agent: agent_1, tick: 205}
  task_39: {agent: agent_2, tick: 101}
  task_40: {agent: agent_0, tick: 64}
  task_41: {agent: agent_5, tick: 215}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_3, tick: 247}
  task_45: {agent: agent_6, tick: 63}
  task_46: {agent: agent_7, tick: 357}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_1, tick: 278}
  task_49: {agent: agent_3, tick: 289}
wall_time_s: 0.401675728
