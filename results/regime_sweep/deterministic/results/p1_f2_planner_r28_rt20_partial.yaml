mission: problem_1
approach: planner
seed: 112028
makespan_ticks: 428
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 101, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_6, tick: 320, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 375}
  task_1: {agent: agent_1, tick: 284}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 263}
  task_4: {agent: agent_4, tick: 300}
  task_5: {agent: agent_4, tick: 100}
  task_6: {agent: agent_5, tick: 183}
  task_7: {agent: agent_1, tick: 171}
  task_8: {agent: agent_5, tick: 383}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_3, tick: 229}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_0, tick: 311}
  task_14: {agent: agent_8, tick: 367}
  task_15: {agent: agent_6, tick: 413}
  task_16: {agent: agent_8, tick: 81}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_5, tick: 274}
  task_19: {agent: agent_8, tick: 228}
  task_20: {agent: agent_0, tick: 219}
  task_21: {agent: agent_6, tick: 220}
  task_22: {agent: agent_2, tick: 198}
  task_23: {agent: agent_0, tick: 415}
  task_24: {agent: agent_8, tick: 286}
  task_25: {agent: agent_3, tick: 102}
  task_26: {agent: agent_1, tick: 263}
  task_27: {agent: agent_2, tick: 379}
  task_28: {agent: agent_0, tick: 84}
  task_29: {agent: agent_4, tick: 371}
  task_30: {agent: agent_9, tick: 397}
  task_31: {agent: agent_3, tick: 210}
  task_32: {agent: agent_9, tick: 199}
  task_33: {agent: agent_6, tick: 266}
  task_34: {agent: agent_2, tick: 273}
  task_35: {agent: agent_5, tick: 427}
  task_36: {agent: agent_3, tick: 387}
  task_37: {agent: agent_3, tick: 304}
  task_38: {agent: agent_4, tick: 176}
  task_39: {agent: agent_9, tick: 291}
  task_40: {agent: agent_0, tick: 351}
  task_41: {agent: agent_2, tick: 424}
  task_42: {agent: agent_6, tick: 155}
  task_43: {agent: agent_7, tick: 281}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 191}
  task_46: {agent: agent_6, tick: 65}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.275040433
