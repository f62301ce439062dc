mission: problem_1
approach: planner
seed: 112005
makespan_ticks: 509
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 317, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 303}
  task_1: {agent: agent_2, tick: 145}
  task_2: {agent: agent_6, tick: 481}
  task_3: {agent: agent_6, tick: 259}
  task_4: {agent: agent_6, tick: 296}
  task_5: {agent: agent_1, tick: 406}
  task_6: {agent: agent_2, tick: 207}
  task_7: {agent: agent_1, tick: 219}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 239}
  task_10: {agent: agent_5, tick: 507}
  task_11: {agent: agent_5, tick: 268}
  task_12: {agent: agent_2, tick: 287}
  task_13: {agent: agent_5, tick: 436}
  task_14: {agent: agent_7, tick: 154}
  task_15: {agent: agent_6, tick: 461}
  task_16: {agent: agent_5, tick: 318}
  task_17: {agent: agent_9, tick: 458}
  task_18: {agent: agent_5, tick: 188}
  task_19: {agent: agent_7, tick: 505}
  task_20: {agent: agent_9, tick: 184}
  task_21: {agent: agent_2, tick: 508}
  task_22: {agent: agent_3, tick: 503}
  task_23: {agent: agent_3, tick: 290}
  task_24: {agent: agent_7, tick: 434}
  task_25: {agent: agent_5, tick: 475}
  task_26: {agent: agent_1, tick: 485}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_5, tick: 209}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 262}
  task_32: {agent: agent_2, tick: 438}
  task_33: {agent: agent_6, tick: 178}
  task_34: {agent: agent_3, tick: 214}
  task_35: {agent: agent_2, tick: 236}
  task_36: {agent: agent_4, tick: 198}
  task_37: {agent: agent_4, tick: 249}
  task_38: {agent: agent_4, tick: 504}
  task_39: {agent: agent_9, tick: 239}
  task_40: {agent: agent_9, tick: 317}
  task_41: {agent: agent_3, tick: 172}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 179}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 258}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_4, tick: 440}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.780821677
