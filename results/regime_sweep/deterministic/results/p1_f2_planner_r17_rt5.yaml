mission: problem_1
approach: planner
seed: 112017
makespan_ticks: 456
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 174, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 399}
  task_1: {agent: agent_4, tick: 304}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_4, tick: 266}
  task_4: {agent: agent_6, tick: 261}
  task_5: {agent: agent_5, tick: 153}
  task_6: {agent: agent_5, tick: 365}
  task_7: {agent: agent_1, tick: 349}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_3, tick: 311}
  task_10: {agent: agent_6, tick: 419}
  task_11: {agent: agent_3, tick: 259}
  task_12: {agent: agent_5, tick: 315}
  task_13: {agent: agent_4, tick: 395}
  task_14: {agent: agent_6, tick: 391}
  task_15: {agent: agent_6, tick: 253}
  task_16: {agent: agent_3, tick: 209}
  task_17: {agent: agent_9, tick: 414}
  task_18: {agent: agent_3, tick: 357}
  task_19: {agent: agent_8, tick: 395}
  task_20: {agent: agent_0, tick: 353}
  task_21: {agent: agent_5, tick: 229}
  task_22: {agent: agent_5, tick: 444}
  task_23: {agent: agent_1, tick: 427}
  task_24: {agent: agent_8, tick: 324}
  task_25: {agent: agent_6, tick: 452}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 134}
  task_28: {agent: agent_4, tick: 156}
  task_29: {agent: agent_1, tick: 231}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 156}
  task_32: {agent: agent_0, tick: 258}
  task_33: {agent: agent_3, tick: 404}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 439}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 150}
  task_39: {agent: agent_0, tick: 453}
  task_40: {agent: agent_9, tick: 330}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 136}
  task_43: {agent: agent_8, tick: 268}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 455}
  task_46: {agent: agent_3, tick: 439}
  task_47: {agent: agent_9, tick: 242}
  task_48: {agent: agent_0, tick: 149}
  task_49: {agent: agent_6, tick: 305}
wall_time_s: 0.352744794
