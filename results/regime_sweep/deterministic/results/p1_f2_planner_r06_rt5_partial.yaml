mission: problem_1
approach: planner
seed: 112006
makespan_ticks: 388
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 121, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_3, tick: 215, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 274}
  task_1: {agent: agent_0, tick: 143}
  task_2: {agent: agent_6, tick: 167}
  task_3: {agent: agent_4, tick: 121}
  task_4: {agent: agent_6, tick: 35}
  task_5: {agent: agent_0, tick: 107}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_6, tick: 117}
  task_8: {agent: agent_2, tick: 108}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_3, tick: 202}
  task_11: {agent: agent_8, tick: 148}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_3, tick: 272}
  task_14: {agent: agent_8, tick: 358}
  task_15: {agent: agent_8, tick: 279}
  task_16: {agent: agent_3, tick: 89}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 82}
  task_19: {agent: agent_7, tick: 291}
  task_20: {agent: agent_9, tick: 304}
  task_21: {agent: agent_6, tick: 337}
  task_22: {agent: agent_3, tick: 180}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 348}
  task_25: {agent: agent_8, tick: 387}
  task_26: {agent: agent_0, tick: 206}
  task_27: {agent: agent_2, tick: 268}
  task_28: {agent: agent_3, tick: 386}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_0, tick: 357}
  task_31: {agent: agent_3, tick: 46}
  task_32: {agent: agent_6, tick: 267}
  task_33: {agent: agent_6, tick: 383}
  task_34: {agent: agent_2, tick: 305}
  task_35: {agent: agent_5, tick: 361}
  task_36: {agent: agent_3, tick: 316}
  task_37: {agent: agent_4, tick: 257}
  task_38: {agent: agent_1, tick: 330}
  task_39: {agent: agent_9, tick: 359}
  task_40: {agent: agent_9, tick: 179}
  task_41: {agent: agent_2, tick: 361}
  task_42: {agent: agent_0, tick: 322}
  task_43: {agent: agent_7, tick: 177}
  task_44: {agent: agent_5, tick: 298}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_5, tick: 236}
  task_47: {agent: agent_0, tick: 64}
  task_48: {agent: agent_0, tick: 281}
  task_49: {agent: agent_8, tick: 181}
wall_time_s: 0.526600494
