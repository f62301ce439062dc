mission: problem_1
approach: planner
seed: 111024
makespan_ticks: 351
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 104, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_3, tick: 210}
  task_2: {agent: agent_0, tick: 350}
  task_3: {agent: agent_5, tick: 76}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_4, tick: 279}
  task_6: {agent: agent_2, tick: 227}
  task_7: {agent: agent_1, tick: 261}
  task_8: {agent: agent_2, tick: 88}
  task_9: {agent: agent_6, tick: 147}
  task_10: {agent: agent_6, tick: 345}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 158}
  task_13: {agent: agent_1, tick: 188}
  task_14: {agent: agent_7, tick: 260}
  task_15: {agent: agent_8, tick: 201}
  task_16: {agent: agent_7, tick: 299}
  task_17: {agent: agent_0, tick: 244}
  task_18: {agent: agent_5, tick: 257}
  task_19: {agent: agent_3, tick: 349}
  task_20: {agent: agent_9, tick: 180}
  task_21: {agent: agent_5, tick: 166}
  task_22: {agent: agent_6, tick: 324}
  task_23: {agent: agent_1, tick: 339}
  task_24: {agent: agent_3, tick: 278}
  task_25: {agent: agent_7, tick: 346}
  task_26: {agent: agent_4, tick: 179}
  task_27: {agent: agent_2, tick: 350}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 337}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_6, tick: 209}
  task_32: {agent: agent_6, tick: 69}
  task_33: {agent: agent_5, tick: 213}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 193}
  task_36: {agent: agent_2, tick: 280}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 249}
  task_39: {agent: agent_9, tick: 299}
  task_40: {agent: agent_0, tick: 298}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 231}
  task_43: {agent: agent_7, tick: 193}
  task_44: {agent: agent_6, tick: 96}
  task_45: {agent: agent_8, tick: 344}
  task_46: {agent: agent_8, tick: 266}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_5, tick: 348}
  task_49: {agent: agent_7, tick: 46}
wall_time_s: 0.174203435
