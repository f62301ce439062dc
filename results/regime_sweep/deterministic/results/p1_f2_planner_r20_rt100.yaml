mission: problem_1
approach: planner
seed: 112020
makespan_ticks: 632
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 85, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 327, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 631}
  task_1: {agent: agent_1, tick: 228}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_1, tick: 562}
  task_4: {agent: agent_2, tick: 279}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_4, tick: 485}
  task_8: {agent: agent_6, tick: 263}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_5, tick: 284}
  task_11: {agent: agent_7, tick: 290}
  task_12: {agent: agent_6, tick: 311}
  task_13: {agent: agent_4, tick: 538}
  task_14: {agent: agent_5, tick: 506}
  task_15: {agent: agent_8, tick: 523}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 630}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 619}
  task_20: {agent: agent_0, tick: 499}
  task_21: {agent: agent_2, tick: 232}
  task_22: {agent: agent_5, tick: 476}
  task_23: {agent: agent_0, tick: 592}
  task_24: {agent: agent_7, tick: 547}
  task_25: {agent: agent_8, tick: 608}
  task_26: {agent: agent_4, tick: 240}
  task_27: {agent: agent_6, tick: 583}
  task_28: {agent: agent_5, tick: 599}
  task_29: {agent: agent_0, tick: 220}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_6, tick: 533}
  task_32: {agent: agent_0, tick: 84}
  task_33: {agent: agent_3, tick: 276}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 320}
  task_38: {agent: agent_1, tick: 291}
  task_39: {agent: agent_2, tick: 596}
  task_40: {agent: agent_2, tick: 321}
  task_41: {agent: agent_6, tick: 627}
  task_42: {agent: agent_2, tick: 528}
  task_43: {agent: agent_7, tick: 236}
  task_44: {agent: agent_7, tick: 465}
  task_45: {agent: agent_8, tick: 281}
  task_46: {agent: agent_8, tick: 203}
  task_47: {agent: agent_0, tick: 270}
  task_48: {agent: agent_1, tick: 483}
  task_49: {agent: agent_7, tick: 323}
wall_time_s: 0.433285051
