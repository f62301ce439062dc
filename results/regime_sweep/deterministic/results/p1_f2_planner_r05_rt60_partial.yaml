mission: problem_1
approach: planner
seed: 112005
makespan_ticks: 480
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 241, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 417}
  task_1: {agent: agent_4, tick: 178}
  task_2: {agent: agent_9, tick: 237}
  task_3: {agent: agent_1, tick: 479}
  task_4: {agent: agent_0, tick: 310}
  task_5: {agent: agent_1, tick: 397}
  task_6: {agent: agent_3, tick: 204}
  task_7: {agent: agent_4, tick: 416}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_6, tick: 338}
  task_10: {agent: agent_3, tick: 471}
  task_11: {agent: agent_8, tick: 233}
  task_12: {agent: agent_2, tick: 357}
  task_13: {agent: agent_4, tick: 469}
  task_14: {agent: agent_3, tick: 391}
  task_15: {agent: agent_5, tick: 187}
  task_16: {agent: agent_5, tick: 341}
  task_17: {agent: agent_6, tick: 409}
  task_18: {agent: agent_7, tick: 444}
  task_19: {agent: agent_7, tick: 236}
  task_20: {agent: agent_2, tick: 196}
  task_21: {agent: agent_6, tick: 177}
  task_22: {agent: agent_3, tick: 450}
  task_23: {agent: agent_6, tick: 425}
  task_24: {agent: agent_8, tick: 475}
  task_25: {agent: agent_8, tick: 381}
  task_26: {agent: agent_1, tick: 190}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 239}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_5, tick: 426}
  task_32: {agent: agent_9, tick: 213}
  task_33: {agent: agent_6, tick: 224}
  task_34: {agent: agent_5, tick: 377}
  task_35: {agent: agent_2, tick: 474}
  task_36: {agent: agent_0, tick: 374}
  task_37: {agent: agent_0, tick: 425}
  task_38: {agent: agent_0, tick: 201}
  task_39: {agent: agent_9, tick: 448}
  task_40: {agent: agent_9, tick: 346}
  task_41: {agent: agent_5, tick: 470}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 179}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 357}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_1, tick: 357}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.25949385
