mission: problem_1
approach: planner
seed: 112022
makespan_ticks: 432
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 116, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 246, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 427}
  task_1: {agent: agent_4, tick: 421}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 325}
  task_4: {agent: agent_1, tick: 224}
  task_5: {agent: agent_6, tick: 180}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_1, tick: 186}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 172}
  task_10: {agent: agent_2, tick: 92}
  task_11: {agent: agent_8, tick: 296}
  task_12: {agent: agent_5, tick: 194}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_3, tick: 212}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 428}
  task_17: {agent: agent_0, tick: 403}
  task_18: {agent: agent_8, tick: 219}
  task_19: {agent: agent_7, tick: 316}
  task_20: {agent: agent_0, tick: 100}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 330}
  task_23: {agent: agent_0, tick: 365}
  task_24: {agent: agent_7, tick: 191}
  task_25: {agent: agent_3, tick: 241}
  task_26: {agent: agent_1, tick: 369}
  task_27: {agent: agent_5, tick: 348}
  task_28: {agent: agent_4, tick: 171}
  task_29: {agent: agent_5, tick: 431}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_3, tick: 86}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 375}
  task_34: {agent: agent_3, tick: 404}
  task_35: {agent: agent_5, tick: 228}
  task_36: {agent: agent_3, tick: 168}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_6, tick: 236}
  task_39: {agent: agent_0, tick: 205}
  task_40: {agent: agent_0, tick: 301}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_6, tick: 307}
  task_43: {agent: agent_8, tick: 391}
  task_44: {agent: agent_8, tick: 113}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_6, tick: 412}
  task_48: {agent: agent_4, tick: 401}
  task_49: {agent: agent_7, tick: 413}
wall_time_s: 0.252049041
