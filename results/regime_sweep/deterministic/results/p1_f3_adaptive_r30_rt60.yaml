mission: problem_1
approach: adaptive
seed: 113030
makespan_ticks: 503
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 138, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 342, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_8, tick: 393, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 1, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 348}
  task_1: {agent: agent_5, tick: 105}
  task_2: {agent: agent_0, tick: 102}
  task_3: {agent: agent_0, tick: 300}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_4, tick: 219}
  task_6: {agent: agent_2, tick: 382}
  task_7: {agent: agent_2, tick: 359}
  task_8: {agent: agent_2, tick: 108}
  task_9: {agent: agent_7, tick: 309}
  task_10: {agent: agent_5, tick: 403}
  task_11: {agent: agent_8, tick: 132}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_6, tick: 329}
  task_14: {agent: agent_5, tick: 323}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_8, tick: 81}
  task_17: {agent: agent_0, tick: 399}
  task_18: {agent: agent_7, tick: 356}
  task_19: {agent: agent_5, tick: 502}
  task_20: {agent: agent_2, tick: 270}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_5, tick: 381}
  task_23: {agent: agent_3, tick: 387}
  task_24: {agent: agent_6, tick: 247}
  task_25: {agent: agent_8, tick: 287}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 103}
  task_28: {agent: agent_3, tick: 347}
  task_29: {agent: agent_3, tick: 270}
  task_30: {agent: agent_0, tick: 86}
  task_31: {agent: agent_3, tick: 136}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 61}
  task_34: {agent: agent_3, tick: 447}
  task_35: {agent: agent_6, tick: 266}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_1, tick: 107}
  task_38: {agent: agent_4, tick: 132}
  task_39: {agent: agent_9, tick: 309}
  task_40: {agent: agent_9, tick: 387}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_9, tick: 241}
  task_43: {agent: agent_7, tick: 249}
  task_44: {agent: agent_7, tick: 104}
  task_45: {agent: agent_5, tick: 229}
  task_46: {agent: agent_7, tick: 399}
  task_47: {agent: agent_9, tick: 112}
  task_48: {agent: agent_4, tick: 294}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.176821673
