mission: problem_1
approach: planner
seed: 112017
makespan_ticks: 486
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 189, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 429}
  task_1: {agent: agent_4, tick: 334}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_4, tick: 296}
  task_4: {agent: agent_6, tick: 291}
  task_5: {agent: agent_5, tick: 168}
  task_6: {agent: agent_5, tick: 395}
  task_7: {agent: agent_1, tick: 379}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_3, tick: 341}
  task_10: {agent: agent_6, tick: 449}
  task_11: {agent: agent_3, tick: 289}
  task_12: {agent: agent_5, tick: 345}
  task_13: {agent: agent_4, tick: 425}
  task_14: {agent: agent_6, tick: 421}
  task_15: {agent: agent_6, tick: 283}
  task_16: {agent: agent_3, tick: 239}
  task_17: {agent: agent_9, tick: 444}
  task_18: {agent: agent_3, tick: 387}
  task_19: {agent: agent_8, tick: 425}
  task_20: {agent: agent_0, tick: 383}
  task_21: {agent: agent_5, tick: 259}
  task_22: {agent: agent_5, tick: 474}
  task_23: {agent: agent_1, tick: 457}
  task_24: {agent: agent_8, tick: 354}
  task_25: {agent: agent_6, tick: 482}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 149}
  task_28: {agent: agent_4, tick: 171}
  task_29: {agent: agent_1, tick: 261}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 171}
  task_32: {agent: agent_0, tick: 288}
  task_33: {agent: agent_3, tick: 434}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 469}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 165}
  task_39: {agent: agent_0, tick: 483}
  task_40: {agent: agent_9, tick: 360}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 151}
  task_43: {agent: agent_8, tick: 298}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 485}
  task_46: {agent: agent_3, tick: 469}
  task_47: {agent: agent_9, tick: 272}
  task_48: {agent: agent_0, tick: 164}
  task_49: {agent: agent_6, tick: 335}
wall_time_s: 0.510477123
