mission: problem_1
approach: planner
seed: 112004
makespan_ticks: 524
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 78, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 232, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 187}
  task_1: {agent: agent_6, tick: 68}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_0, tick: 516}
  task_4: {agent: agent_0, tick: 36}
  task_5: {agent: agent_4, tick: 215}
  task_6: {agent: agent_2, tick: 420}
  task_7: {agent: agent_0, tick: 346}
  task_8: {agent: agent_6, tick: 181}
  task_9: {agent: agent_5, tick: 197}
  task_10: {agent: agent_3, tick: 411}
  task_11: {agent: agent_5, tick: 461}
  task_12: {agent: agent_3, tick: 523}
  task_13: {agent: agent_0, tick: 215}
  task_14: {agent: agent_7, tick: 182}
  task_15: {agent: agent_8, tick: 516}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 341}
  task_18: {agent: agent_7, tick: 401}
  task_19: {agent: agent_8, tick: 400}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_2, tick: 334}
  task_22: {agent: agent_3, tick: 389}
  task_23: {agent: agent_5, tick: 521}
  task_24: {agent: agent_8, tick: 328}
  task_25: {agent: agent_7, tick: 211}
  task_26: {agent: agent_4, tick: 412}
  task_27: {agent: agent_3, tick: 222}
  task_28: {agent: agent_4, tick: 489}
  task_29: {agent: agent_5, tick: 402}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_5, tick: 493}
  task_32: {agent: agent_0, tick: 439}
  task_33: {agent: agent_5, tick: 369}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 472}
  task_36: {agent: agent_2, tick: 514}
  task_37: {agent: agent_2, tick: 474}
  task_38: {agent: agent_4, tick: 185}
  task_39: {agent: agent_9, tick: 472}
  task_40: {agent: agent_0, tick: 168}
  task_41: {agent: agent_3, tick: 173}
  task_42: {agent: agent_9, tick: 172}
  task_43: {agent: agent_8, tick: 207}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_7, tick: 523}
  task_46: {agent: agent_7, tick: 445}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 350}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.495151113
