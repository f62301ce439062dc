mission: problem_1
approach: planner
seed: 112029
makespan_ticks: 478
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 206, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 284, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_3, tick: 418}
  task_1: {agent: agent_0, tick: 267}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 459}
  task_4: {agent: agent_5, tick: 267}
  task_5: {agent: agent_1, tick: 169}
  task_6: {agent: agent_5, tick: 192}
  task_7: {agent: agent_3, tick: 100}
  task_8: {agent: agent_3, tick: 367}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_2, tick: 88}
  task_11: {agent: agent_8, tick: 275}
  task_12: {agent: agent_3, tick: 162}
  task_13: {agent: agent_2, tick: 190}
  task_14: {agent: agent_7, tick: 447}
  task_15: {agent: agent_8, tick: 112}
  task_16: {agent: agent_6, tick: 106}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 83}
  task_19: {agent: agent_7, tick: 374}
  task_20: {agent: agent_9, tick: 395}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_2, tick: 147}
  task_23: {agent: agent_6, tick: 454}
  task_24: {agent: agent_5, tick: 157}
  task_25: {agent: agent_7, tick: 477}
  task_26: {agent: agent_1, tick: 420}
  task_27: {agent: agent_2, tick: 379}
  task_28: {agent: agent_6, tick: 415}
  task_29: {agent: agent_0, tick: 74}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_5, tick: 366}
  task_32: {agent: agent_0, tick: 390}
  task_33: {agent: agent_5, tick: 471}
  task_34: {agent: agent_2, tick: 416}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 104}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 139}
  task_39: {agent: agent_9, tick: 275}
  task_40: {agent: agent_6, tick: 78}
  task_41: {agent: agent_2, tick: 472}
  task_42: {agent: agent_9, tick: 445}
  task_43: {agent: agent_8, tick: 181}
  task_44: {agent: agent_8, tick: 41}
  task_45: {agent: agent_8, tick: 449}
  task_46: {agent: agent_3, tick: 470}
  task_47: {agent: agent_0, tick: 124}
  task_48: {agent: agent_4, tick: 380}
  task_49: {agent: agent_8, tick: 346}
wall_time_s: 0.253533364
