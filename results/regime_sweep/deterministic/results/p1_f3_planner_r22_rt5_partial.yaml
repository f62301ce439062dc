mission: problem_1
approach: planner
seed: 113022
makespan_ticks: 453
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 134, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_0, tick: 278, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 321, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_3, tick: 320}
  task_1: {agent: agent_4, tick: 177}
  task_2: {agent: agent_0, tick: 273}
  task_3: {agent: agent_1, tick: 448}
  task_4: {agent: agent_1, tick: 305}
  task_5: {agent: agent_4, tick: 444}
  task_6: {agent: agent_3, tick: 161}
  task_7: {agent: agent_3, tick: 213}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_8, tick: 128}
  task_10: {agent: agent_2, tick: 316}
  task_11: {agent: agent_7, tick: 443}
  task_12: {agent: agent_6, tick: 113}
  task_13: {agent: agent_3, tick: 100}
  task_14: {agent: agent_5, tick: 450}
  task_15: {agent: agent_7, tick: 403}
  task_16: {agent: agent_7, tick: 204}
  task_17: {agent: agent_0, tick: 373}
  task_18: {agent: agent_8, tick: 88}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_0, tick: 233}
  task_21: {agent: agent_2, tick: 86}
  task_22: {agent: agent_3, tick: 452}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 194}
  task_25: {agent: agent_7, tick: 251}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_5, tick: 322}
  task_28: {agent: agent_4, tick: 361}
  task_29: {agent: agent_1, tick: 367}
  task_30: {agent: agent_9, tick: 85}
  task_31: {agent: agent_8, tick: 193}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 189}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 242}
  task_36: {agent: agent_1, tick: 227}
  task_37: {agent: agent_2, tick: 400}
  task_38: {agent: agent_4, tick: 240}
  task_39: {agent: agent_9, tick: 193}
  task_40: {agent: agent_6, tick: 246}
  task_41: {agent: agent_5, tick: 370}
  task_42: {agent: agent_0, tick: 112}
  task_43: {agent: agent_6, tick: 209}
  task_44: {agent: agent_8, tick: 444}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_8, tick: 382}
  task_47: {agent: agent_2, tick: 116}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.323999077
