mission: problem_1
approach: planner
seed: 112021
makespan_ticks: 503
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 85, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 303, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 281}
  task_1: {agent: agent_4, tick: 442}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 289}
  task_4: {agent: agent_0, tick: 37}
  task_5: {agent: agent_6, tick: 37}
  task_6: {agent: agent_6, tick: 437}
  task_7: {agent: agent_6, tick: 414}
  task_8: {agent: agent_5, tick: 188}
  task_9: {agent: agent_8, tick: 211}
  task_10: {agent: agent_2, tick: 68}
  task_11: {agent: agent_8, tick: 46}
  task_12: {agent: agent_6, tick: 499}
  task_13: {agent: agent_0, tick: 279}
  task_14: {agent: agent_7, tick: 409}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_8, tick: 484}
  task_17: {agent: agent_2, tick: 407}
  task_18: {agent: agent_8, tick: 258}
  task_19: {agent: agent_5, tick: 432}
  task_20: {agent: agent_9, tick: 217}
  task_21: {agent: agent_6, tick: 238}
  task_22: {agent: agent_2, tick: 194}
  task_23: {agent: agent_1, tick: 449}
  task_24: {agent: agent_8, tick: 418}
  task_25: {agent: agent_7, tick: 439}
  task_26: {agent: agent_5, tick: 256}
  task_27: {agent: agent_2, tick: 292}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 208}
  task_30: {agent: agent_0, tick: 60}
  task_31: {agent: agent_7, tick: 272}
  task_32: {agent: agent_2, tick: 502}
  task_33: {agent: agent_6, tick: 180}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 471}
  task_36: {agent: agent_0, tick: 231}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 236}
  task_39: {agent: agent_0, tick: 433}
  task_40: {agent: agent_0, tick: 202}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 267}
  task_43: {agent: agent_7, tick: 201}
  task_44: {agent: agent_8, tick: 178}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_6, tick: 73}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 422}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.535584468
