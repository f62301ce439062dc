mission: problem_1
approach: planner
seed: 113019
makespan_ticks: 737
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 116, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_3, tick: 331, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 503, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 466}
  task_1: {agent: agent_2, tick: 305}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 275}
  task_4: {agent: agent_1, tick: 106}
  task_5: {agent: agent_0, tick: 252}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_1, tick: 297}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_2, tick: 490}
  task_11: {agent: agent_8, tick: 97}
  task_12: {agent: agent_2, tick: 107}
  task_13: {agent: agent_5, tick: 246}
  task_14: {agent: agent_8, tick: 295}
  task_15: {agent: agent_6, tick: 89}
  task_16: {agent: agent_3, tick: 239}
  task_17: {agent: agent_9, tick: 686}
  task_18: {agent: agent_7, tick: 107}
  task_19: {agent: agent_7, tick: 481}
  task_20: {agent: agent_2, tick: 283}
  task_21: {agent: agent_6, tick: 647}
  task_22: {agent: agent_5, tick: 727}
  task_23: {agent: agent_1, tick: 473}
  task_24: {agent: agent_5, tick: 639}
  task_25: {agent: agent_8, tick: 325}
  task_26: {agent: agent_0, tick: 493}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 635}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 296}
  task_32: {agent: agent_9, tick: 104}
  task_33: {agent: agent_2, tick: 736}
  task_34: {agent: agent_3, tick: 89}
  task_35: {agent: agent_5, tick: 467}
  task_36: {agent: agent_3, tick: 684}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_0, tick: 307}
  task_39: {agent: agent_6, tick: 736}
  task_40: {agent: agent_9, tick: 504}
  task_41: {agent: agent_6, tick: 289}
  task_42: {agent: agent_9, tick: 265}
  task_43: {agent: agent_8, tick: 730}
  task_44: {agent: agent_7, tick: 249}
  task_45: {agent: agent_8, tick: 640}
  task_46: {agent: agent_7, tick: 53}
  task_47: {agent: agent_9, tick: 314}
  task_48: {agent: agent_0, tick: 100}
  task_49: {agent: agent_8, tick: 74}
wall_time_s: 0.335376865
