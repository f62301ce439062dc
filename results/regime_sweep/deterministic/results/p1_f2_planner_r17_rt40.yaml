mission: problem_1
approach: planner
seed: 112017
makespan_ticks: 526
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 209, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 469}
  task_1: {agent: agent_4, tick: 374}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_4, tick: 336}
  task_4: {agent: agent_6, tick: 331}
  task_5: {agent: agent_5, tick: 188}
  task_6: {agent: agent_5, tick: 435}
  task_7: {agent: agent_1, tick: 419}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_3, tick: 381}
  task_10: {agent: agent_6, tick: 489}
  task_11: {agent: agent_3, tick: 329}
  task_12: {agent: agent_5, tick: 385}
  task_13: {agent: agent_4, tick: 465}
  task_14: {agent: agent_6, tick: 461}
  task_15: {agent: agent_6, tick: 323}
  task_16: {agent: agent_3, tick: 279}
  task_17: {agent: agent_9, tick: 484}
  task_18: {agent: agent_3, tick: 427}
  task_19: {agent: agent_8, tick: 465}
  task_20: {agent: agent_0, tick: 423}
  task_21: {agent: agent_5, tick: 299}
  task_22: {agent: agent_5, tick: 514}
  task_23: {agent: agent_1, tick: 497}
  task_24: {agent: agent_8, tick: 394}
  task_25: {agent: agent_6, tick: 522}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 169}
  task_28: {agent: agent_4, tick: 191}
  task_29: {agent: agent_1, tick: 301}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 191}
  task_32: {agent: agent_0, tick: 328}
  task_33: {agent: agent_3, tick: 474}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 509}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 185}
  task_39: {agent: agent_0, tick: 523}
  task_40: {agent: agent_9, tick: 400}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 171}
  task_43: {agent: agent_8, tick: 338}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 525}
  task_46: {agent: agent_3, tick: 509}
  task_47: {agent: agent_9, tick: 312}
  task_48: {agent: agent_0, tick: 184}
  task_49: {agent: agent_6, tick: 375}
wall_time_s: 0.313492553
