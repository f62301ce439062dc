mission: problem_1
approach: planner
seed: 112020
makespan_ticks: 512
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 85, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 267, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 511}
  task_1: {agent: agent_1, tick: 168}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_1, tick: 442}
  task_4: {agent: agent_2, tick: 219}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_4, tick: 365}
  task_8: {agent: agent_6, tick: 203}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_5, tick: 224}
  task_11: {agent: agent_7, tick: 230}
  task_12: {agent: agent_6, tick: 251}
  task_13: {agent: agent_4, tick: 418}
  task_14: {agent: agent_5, tick: 386}
  task_15: {agent: agent_8, tick: 403}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 510}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 499}
  task_20: {agent: agent_0, tick: 379}
  task_21: {agent: agent_2, tick: 172}
  task_22: {agent: agent_5, tick: 356}
  task_23: {agent: agent_0, tick: 472}
  task_24: {agent: agent_7, tick: 427}
  task_25: {agent: agent_8, tick: 488}
  task_26: {agent: agent_4, tick: 180}
  task_27: {agent: agent_6, tick: 463}
  task_28: {agent: agent_5, tick: 479}
  task_29: {agent: agent_0, tick: 160}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_6, tick: 413}
  task_32: {agent: agent_0, tick: 84}
  task_33: {agent: agent_3, tick: 216}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 260}
  task_38: {agent: agent_1, tick: 231}
  task_39: {agent: agent_2, tick: 476}
  task_40: {agent: agent_2, tick: 261}
  task_41: {agent: agent_6, tick: 507}
  task_42: {agent: agent_2, tick: 408}
  task_43: {agent: agent_7, tick: 176}
  task_44: {agent: agent_7, tick: 345}
  task_45: {agent: agent_8, tick: 221}
  task_46: {agent: agent_8, tick: 143}
  task_47: {agent: agent_0, tick: 210}
  task_48: {agent: agent_1, tick: 363}
  task_49: {agent: agent_7, tick: 263}
wall_time_s: 0.455788975
