mission: problem_1
approach: planner
seed: 111024
makespan_ticks: 341
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 104, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_3, tick: 200}
  task_2: {agent: agent_0, tick: 340}
  task_3: {agent: agent_5, tick: 76}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_4, tick: 269}
  task_6: {agent: agent_2, tick: 217}
  task_7: {agent: agent_1, tick: 251}
  task_8: {agent: agent_2, tick: 88}
  task_9: {agent: agent_6, tick: 137}
  task_10: {agent: agent_6, tick: 335}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 148}
  task_13: {agent: agent_1, tick: 178}
  task_14: {agent: agent_7, tick: 250}
  task_15: {agent: agent_8, tick: 191}
  task_16: {agent: agent_7, tick: 289}
  task_17: {agent: agent_0, tick: 234}
  task_18: {agent: agent_5, tick: 247}
  task_19: {agent: agent_3, tick: 339}
  task_20: {agent: agent_9, tick: 170}
  task_21: {agent: agent_5, tick: 156}
  task_22: {agent: agent_6, tick: 314}
  task_23: {agent: agent_1, tick: 329}
  task_24: {agent: agent_3, tick: 268}
  task_25: {agent: agent_7, tick: 336}
  task_26: {agent: agent_4, tick: 169}
  task_27: {agent: agent_2, tick: 340}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 327}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_6, tick: 199}
  task_32: {agent: agent_6, tick: 69}
  task_33: {agent: agent_5, tick: 203}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 183}
  task_36: {agent: agent_2, tick: 270}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 239}
  task_39: {agent: agent_9, tick: 289}
  task_40: {agent: agent_0, tick: 288}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 221}
  task_43: {agent: agent_7, tick: 183}
  task_44: {agent: agent_6, tick: 96}
  task_45: {agent: agent_8, tick: 334}
  task_46: {agent: agent_8, tick: 256}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_5, tick: 338}
  task_49: {agent: agent_7, tick: 46}
wall_time_s: 0.177855704
