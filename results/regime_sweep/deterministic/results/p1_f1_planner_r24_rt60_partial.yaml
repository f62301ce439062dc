mission: problem_1
approach: planner
seed: 111024
makespan_ticks: 391
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 104, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_3, tick: 250}
  task_2: {agent: agent_0, tick: 390}
  task_3: {agent: agent_5, tick: 76}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_4, tick: 319}
  task_6: {agent: agent_2, tick: 267}
  task_7: {agent: agent_1, tick: 301}
  task_8: {agent: agent_2, tick: 88}
  task_9: {agent: agent_6, tick: 187}
  task_10: {agent: agent_6, tick: 385}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 198}
  task_13: {agent: agent_1, tick: 228}
  task_14: {agent: agent_7, tick: 300}
  task_15: {agent: agent_8, tick: 241}
  task_16: {agent: agent_7, tick: 339}
  task_17: {agent: agent_0, tick: 284}
  task_18: {agent: agent_5, tick: 297}
  task_19: {agent: agent_3, tick: 389}
  task_20: {agent: agent_9, tick: 220}
  task_21: {agent: agent_5, tick: 206}
  task_22: {agent: agent_6, tick: 364}
  task_23: {agent: agent_1, tick: 379}
  task_24: {agent: agent_3, tick: 318}
  task_25: {agent: agent_7, tick: 386}
  task_26: {agent: agent_4, tick: 219}
  task_27: {agent: agent_2, tick: 390}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 377}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_6, tick: 249}
  task_32: {agent: agent_6, tick: 69}
  task_33: {agent: agent_5, tick: 253}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 233}
  task_36: {agent: agent_2, tick: 320}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 289}
  task_39: {agent: agent_9, tick: 339}
  task_40: {agent: agent_0, tick: 338}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 271}
  task_43: {agent: agent_7, tick: 233}
  task_44: {agent: agent_6, tick: 96}
  task_45: {agent: agent_8, tick: 384}
  task_46: {agent: agent_8, tick: 306}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_5, tick: 388}
  task_49: {agent: agent_7, tick: 46}
wall_time_s: 0.281428677
