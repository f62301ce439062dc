mission: problem_1
approach: planner
seed: 112004
makespan_ticks: 406
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 78, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_5, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 140}
  task_1: {agent: agent_6, tick: 68}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_1, tick: 273}
  task_4: {agent: agent_0, tick: 36}
  task_5: {agent: agent_4, tick: 336}
  task_6: {agent: agent_5, tick: 388}
  task_7: {agent: agent_2, tick: 169}
  task_8: {agent: agent_5, tick: 152}
  task_9: {agent: agent_3, tick: 151}
  task_10: {agent: agent_5, tick: 328}
  task_11: {agent: agent_8, tick: 123}
  task_12: {agent: agent_3, tick: 328}
  task_13: {agent: agent_2, tick: 227}
  task_14: {agent: agent_8, tick: 374}
  task_15: {agent: agent_7, tick: 301}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 231}
  task_18: {agent: agent_7, tick: 362}
  task_19: {agent: agent_3, tick: 398}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_6, tick: 162}
  task_22: {agent: agent_5, tick: 306}
  task_23: {agent: agent_1, tick: 391}
  task_24: {agent: agent_8, tick: 311}
  task_25: {agent: agent_8, tick: 403}
  task_26: {agent: agent_4, tick: 160}
  task_27: {agent: agent_2, tick: 396}
  task_28: {agent: agent_1, tick: 352}
  task_29: {agent: agent_4, tick: 395}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_6, tick: 338}
  task_32: {agent: agent_0, tick: 176}
  task_33: {agent: agent_6, tick: 241}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 220}
  task_36: {agent: agent_2, tick: 326}
  task_37: {agent: agent_2, tick: 286}
  task_38: {agent: agent_4, tick: 307}
  task_39: {agent: agent_9, tick: 362}
  task_40: {agent: agent_0, tick: 237}
  task_41: {agent: agent_6, tick: 383}
  task_42: {agent: agent_9, tick: 117}
  task_43: {agent: agent_8, tick: 255}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_3, tick: 278}
  task_46: {agent: agent_7, tick: 405}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 242}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.337531015
