mission: problem_1
approach: planner
seed: 113013
makespan_ticks: 668
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 126, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_5, tick: 304, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 488, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 475}
  task_1: {agent: agent_6, tick: 27}
  task_2: {agent: agent_9, tick: 249}
  task_3: {agent: agent_0, tick: 295}
  task_4: {agent: agent_6, tick: 64}
  task_5: {agent: agent_4, tick: 433}
  task_6: {agent: agent_2, tick: 248}
  task_7: {agent: agent_1, tick: 292}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_5, tick: 484}
  task_11: {agent: agent_6, tick: 106}
  task_12: {agent: agent_5, tick: 125}
  task_13: {agent: agent_2, tick: 302}
  task_14: {agent: agent_7, tick: 608}
  task_15: {agent: agent_8, tick: 116}
  task_16: {agent: agent_8, tick: 630}
  task_17: {agent: agent_6, tick: 622}
  task_18: {agent: agent_3, tick: 615}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_9, tick: 460}
  task_21: {agent: agent_3, tick: 273}
  task_22: {agent: agent_5, tick: 462}
  task_23: {agent: agent_4, tick: 95}
  task_24: {agent: agent_5, tick: 275}
  task_25: {agent: agent_7, tick: 638}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 603}
  task_30: {agent: agent_9, tick: 265}
  task_31: {agent: agent_8, tick: 489}
  task_32: {agent: agent_0, tick: 458}
  task_33: {agent: agent_3, tick: 662}
  task_34: {agent: agent_6, tick: 283}
  task_35: {agent: agent_2, tick: 102}
  task_36: {agent: agent_1, tick: 114}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_1, tick: 635}
  task_39: {agent: agent_9, tick: 617}
  task_40: {agent: agent_2, tick: 667}
  task_41: {agent: agent_6, tick: 439}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_8, tick: 284}
  task_44: {agent: agent_3, tick: 458}
  task_45: {agent: agent_7, tick: 269}
  task_46: {agent: agent_3, tick: 298}
  task_47: {agent: agent_0, tick: 120}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_8, tick: 445}
wall_time_s: 0.344540305
