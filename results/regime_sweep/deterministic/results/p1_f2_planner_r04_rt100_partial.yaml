mission: problem_1
approach: planner
seed: 112004
makespan_ticks: 596
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 78, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_5, tick: 276, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 235}
  task_1: {agent: agent_6, tick: 68}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_1, tick: 463}
  task_4: {agent: agent_0, tick: 36}
  task_5: {agent: agent_4, tick: 526}
  task_6: {agent: agent_5, tick: 578}
  task_7: {agent: agent_2, tick: 264}
  task_8: {agent: agent_5, tick: 247}
  task_9: {agent: agent_3, tick: 246}
  task_10: {agent: agent_5, tick: 518}
  task_11: {agent: agent_8, tick: 218}
  task_12: {agent: agent_3, tick: 518}
  task_13: {agent: agent_2, tick: 417}
  task_14: {agent: agent_8, tick: 564}
  task_15: {agent: agent_7, tick: 491}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 421}
  task_18: {agent: agent_7, tick: 552}
  task_19: {agent: agent_3, tick: 588}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_6, tick: 257}
  task_22: {agent: agent_5, tick: 496}
  task_23: {agent: agent_1, tick: 581}
  task_24: {agent: agent_8, tick: 501}
  task_25: {agent: agent_8, tick: 593}
  task_26: {agent: agent_4, tick: 255}
  task_27: {agent: agent_2, tick: 586}
  task_28: {agent: agent_1, tick: 542}
  task_29: {agent: agent_4, tick: 585}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_6, tick: 528}
  task_32: {agent: agent_0, tick: 271}
  task_33: {agent: agent_6, tick: 431}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 410}
  task_36: {agent: agent_2, tick: 516}
  task_37: {agent: agent_2, tick: 476}
  task_38: {agent: agent_4, tick: 497}
  task_39: {agent: agent_9, tick: 552}
  task_40: {agent: agent_0, tick: 427}
  task_41: {agent: agent_6, tick: 573}
  task_42: {agent: agent_9, tick: 212}
  task_43: {agent: agent_8, tick: 445}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_3, tick: 468}
  task_46: {agent: agent_7, tick: 595}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 432}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.722991916
