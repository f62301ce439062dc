mission: problem_1
approach: planner
seed: 113003
makespan_ticks: 458
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 123, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_5, tick: 207, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_6, tick: 296, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 408}
  task_1: {agent: agent_4, tick: 162}
  task_2: {agent: agent_9, tick: 457}
  task_3: {agent: agent_0, tick: 392}
  task_4: {agent: agent_4, tick: 78}
  task_5: {agent: agent_1, tick: 256}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_5, tick: 379}
  task_8: {agent: agent_2, tick: 435}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_3, tick: 396}
  task_11: {agent: agent_8, tick: 286}
  task_12: {agent: agent_2, tick: 377}
  task_13: {agent: agent_1, tick: 105}
  task_14: {agent: agent_7, tick: 338}
  task_15: {agent: agent_8, tick: 202}
  task_16: {agent: agent_7, tick: 409}
  task_17: {agent: agent_9, tick: 350}
  task_18: {agent: agent_7, tick: 107}
  task_19: {agent: agent_5, tick: 277}
  task_20: {agent: agent_9, tick: 100}
  task_21: {agent: agent_6, tick: 269}
  task_22: {agent: agent_3, tick: 456}
  task_23: {agent: agent_5, tick: 457}
  task_24: {agent: agent_6, tick: 427}
  task_25: {agent: agent_7, tick: 367}
  task_26: {agent: agent_4, tick: 282}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 427}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_3, tick: 115}
  task_32: {agent: agent_0, tick: 457}
  task_33: {agent: agent_6, tick: 61}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 122}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_0, tick: 85}
  task_38: {agent: agent_1, tick: 363}
  task_39: {agent: agent_2, tick: 256}
  task_40: {agent: agent_9, tick: 405}
  task_41: {agent: agent_3, tick: 178}
  task_42: {agent: agent_6, tick: 350}
  task_43: {agent: agent_5, tick: 86}
  task_44: {agent: agent_8, tick: 69}
  task_45: {agent: agent_8, tick: 415}
  task_46: {agent: agent_7, tick: 53}
  task_47: {agent: agent_6, tick: 99}
  task_48: {agent: agent_4, tick: 372}
  task_49: {agent: agent_8, tick: 263}
wall_time_s: 0.327134409
