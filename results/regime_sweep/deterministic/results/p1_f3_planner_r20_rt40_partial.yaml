mission: problem_1
approach: planner
seed: 113020
makespan_ticks: 499
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 76, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 216, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_2, tick: 327, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 402}
  task_1: {agent: agent_0, tick: 431}
  task_2: {agent: agent_9, tick: 327}
  task_3: {agent: agent_4, tick: 483}
  task_4: {agent: agent_6, tick: 419}
  task_5: {agent: agent_4, tick: 401}
  task_6: {agent: agent_6, tick: 295}
  task_7: {agent: agent_4, tick: 166}
  task_8: {agent: agent_5, tick: 210}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_2, tick: 187}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_2, tick: 442}
  task_14: {agent: agent_8, tick: 437}
  task_15: {agent: agent_6, tick: 481}
  task_16: {agent: agent_8, tick: 316}
  task_17: {agent: agent_9, tick: 451}
  task_18: {agent: agent_3, tick: 143}
  task_19: {agent: agent_7, tick: 306}
  task_20: {agent: agent_0, tick: 312}
  task_21: {agent: agent_5, tick: 328}
  task_22: {agent: agent_2, tick: 165}
  task_23: {agent: agent_3, tick: 273}
  task_24: {agent: agent_7, tick: 493}
  task_25: {agent: agent_8, tick: 401}
  task_26: {agent: agent_1, tick: 321}
  task_27: {agent: agent_3, tick: 448}
  task_28: {agent: agent_1, tick: 493}
  task_29: {agent: agent_1, tick: 416}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_8, tick: 146}
  task_32: {agent: agent_9, tick: 303}
  task_33: {agent: agent_5, tick: 440}
  task_34: {agent: agent_2, tick: 321}
  task_35: {agent: agent_5, tick: 140}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_0, tick: 165}
  task_38: {agent: agent_4, tick: 319}
  task_39: {agent: agent_0, tick: 494}
  task_40: {agent: agent_6, tick: 153}
  task_41: {agent: agent_3, tick: 492}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 437}
  task_44: {agent: agent_5, tick: 498}
  task_45: {agent: agent_7, tick: 147}
  task_46: {agent: agent_5, tick: 391}
  task_47: {agent: agent_9, tick: 152}
  task_48: {agent: agent_1, tick: 211}
  task_49: {agent: agent_3, tick: 201}
wall_time_s: 0.340697995
