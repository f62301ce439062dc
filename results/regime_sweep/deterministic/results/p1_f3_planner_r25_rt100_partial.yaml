mission: problem_1
approach: planner
seed: 113025
makespan_ticks: 798
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 97, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_5, tick: 352, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 486, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 279}
  task_1: {agent: agent_2, tick: 262}
  task_2: {agent: agent_2, tick: 773}
  task_3: {agent: agent_4, tick: 647}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_5, tick: 318}
  task_6: {agent: agent_6, tick: 658}
  task_7: {agent: agent_1, tick: 341}
  task_8: {agent: agent_2, tick: 240}
  task_9: {agent: agent_6, tick: 83}
  task_10: {agent: agent_3, tick: 463}
  task_11: {agent: agent_7, tick: 47}
  task_12: {agent: agent_3, tick: 657}
  task_13: {agent: agent_3, tick: 278}
  task_14: {agent: agent_8, tick: 87}
  task_15: {agent: agent_7, tick: 300}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 320}
  task_18: {agent: agent_8, tick: 731}
  task_19: {agent: agent_7, tick: 675}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_3, tick: 751}
  task_22: {agent: agent_3, tick: 339}
  task_23: {agent: agent_4, tick: 723}
  task_24: {agent: agent_8, tick: 309}
  task_25: {agent: agent_8, tick: 215}
  task_26: {agent: agent_4, tick: 334}
  task_27: {agent: agent_6, tick: 750}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_7, tick: 79}
  task_32: {agent: agent_9, tick: 648}
  task_33: {agent: agent_3, tick: 797}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 317}
  task_36: {agent: agent_1, tick: 264}
  task_37: {agent: agent_6, tick: 272}
  task_38: {agent: agent_0, tick: 76}
  task_39: {agent: agent_2, tick: 711}
  task_40: {agent: agent_9, tick: 303}
  task_41: {agent: agent_6, tick: 794}
  task_42: {agent: agent_9, tick: 231}
  task_43: {agent: agent_8, tick: 656}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_5, tick: 676}
  task_46: {agent: agent_8, tick: 774}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 272}
  task_49: {agent: agent_7, tick: 219}
wall_time_s: 0.44084799
