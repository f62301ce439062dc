mission: problem_1
approach: planner
seed: 113020
makespan_ticks: 439
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 76, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 196, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_2, tick: 287, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 342}
  task_1: {agent: agent_0, tick: 371}
  task_2: {agent: agent_9, tick: 287}
  task_3: {agent: agent_4, tick: 423}
  task_4: {agent: agent_6, tick: 359}
  task_5: {agent: agent_4, tick: 341}
  task_6: {agent: agent_6, tick: 255}
  task_7: {agent: agent_4, tick: 146}
  task_8: {agent: agent_5, tick: 190}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_2, tick: 167}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_2, tick: 382}
  task_14: {agent: agent_8, tick: 377}
  task_15: {agent: agent_6, tick: 421}
  task_16: {agent: agent_8, tick: 276}
  task_17: {agent: agent_9, tick: 391}
  task_18: {agent: agent_3, tick: 123}
  task_19: {agent: agent_7, tick: 266}
  task_20: {agent: agent_0, tick: 272}
  task_21: {agent: agent_5, tick: 288}
  task_22: {agent: agent_2, tick: 145}
  task_23: {agent: agent_3, tick: 233}
  task_24: {agent: agent_7, tick: 433}
  task_25: {agent: agent_8, tick: 341}
  task_26: {agent: agent_1, tick: 281}
  task_27: {agent: agent_3, tick: 388}
  task_28: {agent: agent_1, tick: 433}
  task_29: {agent: agent_1, tick: 356}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_8, tick: 126}
  task_32: {agent: agent_9, tick: 263}
  task_33: {agent: agent_5, tick: 380}
  task_34: {agent: agent_2, tick: 281}
  task_35: {agent: agent_5, tick: 120}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_0, tick: 145}
  task_38: {agent: agent_4, tick: 279}
  task_39: {agent: agent_0, tick: 434}
  task_40: {agent: agent_6, tick: 133}
  task_41: {agent: agent_3, tick: 432}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 377}
  task_44: {agent: agent_5, tick: 438}
  task_45: {agent: agent_7, tick: 127}
  task_46: {agent: agent_5, tick: 331}
  task_47: {agent: agent_9, tick: 132}
  task_48: {agent: agent_1, tick: 191}
  task_49: {agent: agent_3, tick: 181}
wall_time_s: 0.342374798
