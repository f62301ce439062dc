mission: problem_1
approach: planner
seed: 112029
makespan_ticks: 598
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 206, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 344, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_3, tick: 538}
  task_1: {agent: agent_0, tick: 327}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 579}
  task_4: {agent: agent_5, tick: 327}
  task_5: {agent: agent_1, tick: 169}
  task_6: {agent: agent_5, tick: 192}
  task_7: {agent: agent_3, tick: 100}
  task_8: {agent: agent_3, tick: 487}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_2, tick: 88}
  task_11: {agent: agent_8, tick: 335}
  task_12: {agent: agent_3, tick: 162}
  task_13: {agent: agent_2, tick: 190}
  task_14: {agent: agent_7, tick: 567}
  task_15: {agent: agent_8, tick: 112}
  task_16: {agent: agent_6, tick: 106}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 83}
  task_19: {agent: agent_7, tick: 494}
  task_20: {agent: agent_9, tick: 515}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_2, tick: 147}
  task_23: {agent: agent_6, tick: 574}
  task_24: {agent: agent_5, tick: 157}
  task_25: {agent: agent_7, tick: 597}
  task_26: {agent: agent_1, tick: 540}
  task_27: {agent: agent_2, tick: 499}
  task_28: {agent: agent_6, tick: 535}
  task_29: {agent: agent_0, tick: 74}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_5, tick: 486}
  task_32: {agent: agent_0, tick: 510}
  task_33: {agent: agent_5, tick: 591}
  task_34: {agent: agent_2, tick: 536}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 104}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 139}
  task_39: {agent: agent_9, tick: 335}
  task_40: {agent: agent_6, tick: 78}
  task_41: {agent: agent_2, tick: 592}
  task_42: {agent: agent_9, tick: 565}
  task_43: {agent: agent_8, tick: 181}
  task_44: {agent: agent_8, tick: 41}
  task_45: {agent: agent_8, tick: 569}
  task_46: {agent: agent_3, tick: 590}
  task_47: {agent: agent_0, tick: 124}
  task_48: {agent: agent_4, tick: 500}
  task_49: {agent: agent_8, tick: 466}
wall_time_s: 0.245154772
