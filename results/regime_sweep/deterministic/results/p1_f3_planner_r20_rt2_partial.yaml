mission: problem_1
approach: planner
seed: 113020
makespan_ticks: 418
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 76, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 207, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_2, tick: 287, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 266}
  task_1: {agent: agent_4, tick: 146}
  task_2: {agent: agent_6, tick: 239}
  task_3: {agent: agent_4, tick: 360}
  task_4: {agent: agent_6, tick: 221}
  task_5: {agent: agent_2, tick: 393}
  task_6: {agent: agent_5, tick: 294}
  task_7: {agent: agent_4, tick: 93}
  task_8: {agent: agent_5, tick: 172}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_2, tick: 120}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_2, tick: 172}
  task_14: {agent: agent_7, tick: 278}
  task_15: {agent: agent_8, tick: 205}
  task_16: {agent: agent_6, tick: 350}
  task_17: {agent: agent_9, tick: 294}
  task_18: {agent: agent_3, tick: 104}
  task_19: {agent: agent_7, tick: 158}
  task_20: {agent: agent_0, tick: 233}
  task_21: {agent: agent_3, tick: 371}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_3, tick: 195}
  task_24: {agent: agent_7, tick: 216}
  task_25: {agent: agent_7, tick: 308}
  task_26: {agent: agent_0, tick: 383}
  task_27: {agent: agent_6, tick: 415}
  task_28: {agent: agent_3, tick: 272}
  task_29: {agent: agent_1, tick: 228}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_8, tick: 108}
  task_32: {agent: agent_9, tick: 195}
  task_33: {agent: agent_3, tick: 417}
  task_34: {agent: agent_6, tick: 327}
  task_35: {agent: agent_5, tick: 102}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_0, tick: 127}
  task_38: {agent: agent_2, tick: 364}
  task_39: {agent: agent_0, tick: 288}
  task_40: {agent: agent_6, tick: 115}
  task_41: {agent: agent_5, tick: 388}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_6, tick: 198}
  task_44: {agent: agent_8, tick: 338}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_8, tick: 276}
  task_47: {agent: agent_9, tick: 114}
  task_48: {agent: agent_1, tick: 173}
  task_49: {agent: agent_3, tick: 161}
wall_time_s: 0.339580631
