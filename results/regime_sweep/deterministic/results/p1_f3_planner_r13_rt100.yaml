mission: problem_1
approach: planner
seed: 113013
makespan_ticks: 779
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 126, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 289, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 463, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 709}
  task_1: {agent: agent_6, tick: 27}
  task_2: {agent: agent_9, tick: 761}
  task_3: {agent: agent_4, tick: 748}
  task_4: {agent: agent_6, tick: 64}
  task_5: {agent: agent_0, tick: 268}
  task_6: {agent: agent_5, tick: 273}
  task_7: {agent: agent_4, tick: 461}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_6, tick: 778}
  task_11: {agent: agent_6, tick: 106}
  task_12: {agent: agent_5, tick: 125}
  task_13: {agent: agent_2, tick: 761}
  task_14: {agent: agent_6, tick: 698}
  task_15: {agent: agent_8, tick: 116}
  task_16: {agent: agent_6, tick: 647}
  task_17: {agent: agent_9, tick: 700}
  task_18: {agent: agent_3, tick: 649}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_0, tick: 776}
  task_21: {agent: agent_3, tick: 273}
  task_22: {agent: agent_6, tick: 756}
  task_23: {agent: agent_4, tick: 95}
  task_24: {agent: agent_3, tick: 774}
  task_25: {agent: agent_8, tick: 776}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_3, tick: 670}
  task_30: {agent: agent_0, tick: 411}
  task_31: {agent: agent_8, tick: 695}
  task_32: {agent: agent_9, tick: 273}
  task_33: {agent: agent_2, tick: 429}
  task_34: {agent: agent_2, tick: 687}
  task_35: {agent: agent_2, tick: 102}
  task_36: {agent: agent_1, tick: 114}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_4, tick: 660}
  task_39: {agent: agent_0, tick: 649}
  task_40: {agent: agent_9, tick: 617}
  task_41: {agent: agent_2, tick: 645}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_8, tick: 284}
  task_44: {agent: agent_6, tick: 450}
  task_45: {agent: agent_8, tick: 459}
  task_46: {agent: agent_3, tick: 405}
  task_47: {agent: agent_0, tick: 120}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_8, tick: 651}
wall_time_s: 0.324019587
