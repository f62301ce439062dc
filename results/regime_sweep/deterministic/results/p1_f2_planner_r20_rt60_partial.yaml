mission: problem_1
approach: planner
seed: 112020
makespan_ticks: 478
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 85, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 309, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 404}
  task_1: {agent: agent_1, tick: 252}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_5, tick: 290}
  task_4: {agent: agent_4, tick: 175}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_4, tick: 419}
  task_8: {agent: agent_2, tick: 221}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_2, tick: 451}
  task_11: {agent: agent_5, tick: 435}
  task_12: {agent: agent_2, tick: 269}
  task_13: {agent: agent_4, tick: 252}
  task_14: {agent: agent_7, tick: 256}
  task_15: {agent: agent_3, tick: 220}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_9, tick: 418}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 477}
  task_20: {agent: agent_0, tick: 241}
  task_21: {agent: agent_6, tick: 304}
  task_22: {agent: agent_2, tick: 429}
  task_23: {agent: agent_5, tick: 461}
  task_24: {agent: agent_7, tick: 405}
  task_25: {agent: agent_7, tick: 219}
  task_26: {agent: agent_1, tick: 424}
  task_27: {agent: agent_3, tick: 302}
  task_28: {agent: agent_3, tick: 470}
  task_29: {agent: agent_5, tick: 209}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 455}
  task_32: {agent: agent_0, tick: 84}
  task_33: {agent: agent_6, tick: 408}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 474}
  task_38: {agent: agent_0, tick: 461}
  task_39: {agent: agent_9, tick: 199}
  task_40: {agent: agent_9, tick: 277}
  task_41: {agent: agent_3, tick: 404}
  task_42: {agent: agent_0, tick: 291}
  task_43: {agent: agent_6, tick: 214}
  task_44: {agent: agent_8, tick: 390}
  task_45: {agent: agent_8, tick: 241}
  task_46: {agent: agent_8, tick: 163}
  task_47: {agent: agent_6, tick: 446}
  task_48: {agent: agent_1, tick: 232}
  task_49: {agent: agent_5, tick: 413}
wall_time_s: 0.319698398
