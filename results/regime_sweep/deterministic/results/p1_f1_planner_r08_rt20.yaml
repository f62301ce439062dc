mission: problem_1
approach: planner
seed: 111008
makespan_ticks: 417
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 109, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 377}
  task_1: {agent: agent_0, tick: 326}
  task_2: {agent: agent_0, tick: 289}
  task_3: {agent: agent_0, tick: 207}
  task_4: {agent: agent_5, tick: 40}
  task_5: {agent: agent_0, tick: 415}
  task_6: {agent: agent_2, tick: 281}
  task_7: {agent: agent_3, tick: 407}
  task_8: {agent: agent_6, tick: 413}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_8, tick: 327}
  task_12: {agent: agent_6, tick: 242}
  task_13: {agent: agent_1, tick: 414}
  task_14: {agent: agent_8, tick: 410}
  task_15: {agent: agent_7, tick: 339}
  task_16: {agent: agent_3, tick: 181}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_5, tick: 262}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_9, tick: 273}
  task_21: {agent: agent_2, tick: 386}
  task_22: {agent: agent_3, tick: 269}
  task_23: {agent: agent_5, tick: 328}
  task_24: {agent: agent_3, tick: 344}
  task_25: {agent: agent_7, tick: 208}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 168}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_0, tick: 244}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_6, tick: 104}
  task_32: {agent: agent_9, tick: 400}
  task_33: {agent: agent_5, tick: 218}
  task_34: {agent: agent_2, tick: 88}
  task_35: {agent: agent_6, tick: 276}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_2, tick: 241}
  task_38: {agent: agent_1, tick: 308}
  task_39: {agent: agent_6, tick: 342}
  task_40: {agent: agent_9, tick: 156}
  task_41: {agent: agent_5, tick: 383}
  task_42: {agent: agent_9, tick: 324}
  task_43: {agent: agent_5, tick: 108}
  task_44: {agent: agent_7, tick: 372}
  task_45: {agent: agent_8, tick: 160}
  task_46: {agent: agent_8, tick: 224}
  task_47: {agent: agent_2, tick: 416}
  task_48: {agent: agent_1, tick: 244}
  task_49: {agent: agent_8, tick: 304}
wall_time_s: 0.171782069
