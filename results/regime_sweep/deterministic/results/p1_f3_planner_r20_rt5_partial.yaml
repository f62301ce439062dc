mission: problem_1
approach: planner
seed: 113020
makespan_ticks: 394
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 76, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_2, tick: 257, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 297}
  task_1: {agent: agent_0, tick: 326}
  task_2: {agent: agent_9, tick: 257}
  task_3: {agent: agent_4, tick: 378}
  task_4: {agent: agent_6, tick: 314}
  task_5: {agent: agent_4, tick: 296}
  task_6: {agent: agent_6, tick: 225}
  task_7: {agent: agent_4, tick: 131}
  task_8: {agent: agent_5, tick: 175}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_2, tick: 152}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_2, tick: 337}
  task_14: {agent: agent_8, tick: 332}
  task_15: {agent: agent_6, tick: 376}
  task_16: {agent: agent_8, tick: 246}
  task_17: {agent: agent_9, tick: 346}
  task_18: {agent: agent_3, tick: 108}
  task_19: {agent: agent_7, tick: 236}
  task_20: {agent: agent_0, tick: 242}
  task_21: {agent: agent_5, tick: 258}
  task_22: {agent: agent_2, tick: 130}
  task_23: {agent: agent_3, tick: 203}
  task_24: {agent: agent_7, tick: 388}
  task_25: {agent: agent_8, tick: 296}
  task_26: {agent: agent_1, tick: 251}
  task_27: {agent: agent_3, tick: 343}
  task_28: {agent: agent_1, tick: 388}
  task_29: {agent: agent_1, tick: 311}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_8, tick: 111}
  task_32: {agent: agent_9, tick: 233}
  task_33: {agent: agent_5, tick: 335}
  task_34: {agent: agent_2, tick: 251}
  task_35: {agent: agent_5, tick: 105}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_0, tick: 130}
  task_38: {agent: agent_4, tick: 249}
  task_39: {agent: agent_0, tick: 389}
  task_40: {agent: agent_6, tick: 118}
  task_41: {agent: agent_3, tick: 387}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 332}
  task_44: {agent: agent_5, tick: 393}
  task_45: {agent: agent_7, tick: 112}
  task_46: {agent: agent_5, tick: 286}
  task_47: {agent: agent_9, tick: 117}
  task_48: {agent: agent_1, tick: 176}
  task_49: {agent: agent_3, tick: 166}
wall_time_s: 0.343066762
