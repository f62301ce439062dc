mission: problem_1
approach: planner
seed: 112004
makespan_ticks: 414
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 78, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 177, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 132}
  task_1: {agent: agent_6, tick: 68}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_0, tick: 406}
  task_4: {agent: agent_0, tick: 36}
  task_5: {agent: agent_4, tick: 160}
  task_6: {agent: agent_2, tick: 310}
  task_7: {agent: agent_0, tick: 236}
  task_8: {agent: agent_6, tick: 126}
  task_9: {agent: agent_5, tick: 142}
  task_10: {agent: agent_3, tick: 301}
  task_11: {agent: agent_5, tick: 351}
  task_12: {agent: agent_3, tick: 413}
  task_13: {agent: agent_0, tick: 160}
  task_14: {agent: agent_7, tick: 127}
  task_15: {agent: agent_8, tick: 406}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 231}
  task_18: {agent: agent_7, tick: 291}
  task_19: {agent: agent_8, tick: 290}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_2, tick: 224}
  task_22: {agent: agent_3, tick: 279}
  task_23: {agent: agent_5, tick: 411}
  task_24: {agent: agent_8, tick: 218}
  task_25: {agent: agent_7, tick: 156}
  task_26: {agent: agent_4, tick: 302}
  task_27: {agent: agent_3, tick: 167}
  task_28: {agent: agent_4, tick: 379}
  task_29: {agent: agent_5, tick: 292}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_5, tick: 383}
  task_32: {agent: agent_0, tick: 329}
  task_33: {agent: agent_5, tick: 259}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 362}
  task_36: {agent: agent_2, tick: 404}
  task_37: {agent: agent_2, tick: 364}
  task_38: {agent: agent_4, tick: 130}
  task_39: {agent: agent_9, tick: 362}
  task_40: {agent: agent_0, tick: 113}
  task_41: {agent: agent_3, tick: 118}
  task_42: {agent: agent_9, tick: 117}
  task_43: {agent: agent_8, tick: 152}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_7, tick: 413}
  task_46: {agent: agent_7, tick: 335}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 240}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.356467967
