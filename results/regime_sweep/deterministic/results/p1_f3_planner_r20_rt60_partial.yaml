mission: problem_1
approach: planner
seed: 113020
makespan_ticks: 559
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 76, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 236, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_2, tick: 367, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 462}
  task_1: {agent: agent_0, tick: 491}
  task_2: {agent: agent_9, tick: 367}
  task_3: {agent: agent_4, tick: 543}
  task_4: {agent: agent_6, tick: 479}
  task_5: {agent: agent_4, tick: 461}
  task_6: {agent: agent_6, tick: 335}
  task_7: {agent: agent_4, tick: 186}
  task_8: {agent: agent_5, tick: 230}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_2, tick: 207}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_2, tick: 502}
  task_14: {agent: agent_8, tick: 497}
  task_15: {agent: agent_6, tick: 541}
  task_16: {agent: agent_8, tick: 356}
  task_17: {agent: agent_9, tick: 511}
  task_18: {agent: agent_3, tick: 163}
  task_19: {agent: agent_7, tick: 346}
  task_20: {agent: agent_0, tick: 352}
  task_21: {agent: agent_5, tick: 368}
  task_22: {agent: agent_2, tick: 185}
  task_23: {agent: agent_3, tick: 313}
  task_24: {agent: agent_7, tick: 553}
  task_25: {agent: agent_8, tick: 461}
  task_26: {agent: agent_1, tick: 361}
  task_27: {agent: agent_3, tick: 508}
  task_28: {agent: agent_1, tick: 553}
  task_29: {agent: agent_1, tick: 476}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_8, tick: 166}
  task_32: {agent: agent_9, tick: 343}
  task_33: {agent: agent_5, tick: 500}
  task_34: {agent: agent_2, tick: 361}
  task_35: {agent: agent_5, tick: 160}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_0, tick: 185}
  task_38: {agent: agent_4, tick: 359}
  task_39: {agent: agent_0, tick: 554}
  task_40: {agent: agent_6, tick: 173}
  task_41: {agent: agent_3, tick: 552}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 497}
  task_44: {agent: agent_5, tick: 558}
  task_45: {agent: agent_7, tick: 167}
  task_46: {agent: agent_5, tick: 451}
  task_47: {agent: agent_9, tick: 172}
  task_48: {agent: agent_1, tick: 231}
  task_49: {agent: agent_3, tick: 221}
wall_time_s: 0.342625835
