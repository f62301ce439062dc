mission: problem_1
approach: adaptive
seed: 112015
makespan_ticks: 346
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 110, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_6, tick: 294, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 290}
  task_1: {agent: agent_1, tick: 246}
  task_2: {agent: agent_9, tick: 148}
  task_3: {agent: agent_4, tick: 290}
  task_4: {agent: agent_2, tick: 41}
  task_5: {agent: agent_1, tick: 339}
  task_6: {agent: agent_3, tick: 72}
  task_7: {agent: agent_1, tick: 134}
  task_8: {agent: agent_2, tick: 182}
  task_9: {agent: agent_7, tick: 172}
  task_10: {agent: agent_3, tick: 236}
  task_11: {agent: agent_7, tick: 212}
  task_12: {agent: agent_5, tick: 159}
  task_13: {agent: agent_3, tick: 125}
  task_14: {agent: agent_3, tick: 156}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_7, tick: 287}
  task_17: {agent: agent_9, tick: 292}
  task_18: {agent: agent_7, tick: 132}
  task_19: {agent: agent_8, tick: 273}
  task_20: {agent: agent_2, tick: 244}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 215}
  task_23: {agent: agent_4, tick: 168}
  task_24: {agent: agent_8, tick: 201}
  task_25: {agent: agent_3, tick: 270}
  task_26: {agent: agent_1, tick: 225}
  task_27: {agent: agent_6, tick: 272}
  task_28: {agent: agent_4, tick: 128}
  task_29: {agent: agent_6, tick: 165}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_7, tick: 244}
  task_32: {agent: agent_9, tick: 209}
  task_33: {agent: agent_6, tick: 133}
  task_34: {agent: agent_5, tick: 337}
  task_35: {agent: agent_5, tick: 108}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 309}
  task_39: {agent: agent_2, tick: 345}
  task_40: {agent: agent_2, tick: 83}
  task_41: {agent: agent_5, tick: 275}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_8, tick: 146}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.105541484
