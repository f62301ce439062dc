mission: problem_1
approach: planner
seed: 112004
makespan_ticks: 516
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 78, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_5, tick: 236, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 195}
  task_1: {agent: agent_6, tick: 68}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_1, tick: 383}
  task_4: {agent: agent_0, tick: 36}
  task_5: {agent: agent_4, tick: 446}
  task_6: {agent: agent_5, tick: 498}
  task_7: {agent: agent_2, tick: 224}
  task_8: {agent: agent_5, tick: 207}
  task_9: {agent: agent_3, tick: 206}
  task_10: {agent: agent_5, tick: 438}
  task_11: {agent: agent_8, tick: 178}
  task_12: {agent: agent_3, tick: 438}
  task_13: {agent: agent_2, tick: 337}
  task_14: {agent: agent_8, tick: 484}
  task_15: {agent: agent_7, tick: 411}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 341}
  task_18: {agent: agent_7, tick: 472}
  task_19: {agent: agent_3, tick: 508}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_6, tick: 217}
  task_22: {agent: agent_5, tick: 416}
  task_23: {agent: agent_1, tick: 501}
  task_24: {agent: agent_8, tick: 421}
  task_25: {agent: agent_8, tick: 513}
  task_26: {agent: agent_4, tick: 215}
  task_27: {agent: agent_2, tick: 506}
  task_28: {agent: agent_1, tick: 462}
  task_29: {agent: agent_4, tick: 505}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_6, tick: 448}
  task_32: {agent: agent_0, tick: 231}
  task_33: {agent: agent_6, tick: 351}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 330}
  task_36: {agent: agent_2, tick: 436}
  task_37: {agent: agent_2, tick: 396}
  task_38: {agent: agent_4, tick: 417}
  task_39: {agent: agent_9, tick: 472}
  task_40: {agent: agent_0, tick: 347}
  task_41: {agent: agent_6, tick: 493}
  task_42: {agent: agent_9, tick: 172}
  task_43: {agent: agent_8, tick: 365}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_3, tick: 388}
  task_46: {agent: agent_7, tick: 515}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 352}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.259017299
