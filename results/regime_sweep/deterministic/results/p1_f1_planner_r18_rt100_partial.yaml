mission: problem_1
approach: planner
seed: 111018
makespan_ticks: 435
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 155, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 85}
  task_1: {agent: agent_1, tick: 307}
  task_2: {agent: agent_0, tick: 273}
  task_3: {agent: agent_4, tick: 382}
  task_4: {agent: agent_4, tick: 291}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_3, tick: 331}
  task_7: {agent: agent_6, tick: 360}
  task_8: {agent: agent_2, tick: 378}
  task_9: {agent: agent_6, tick: 55}
  task_10: {agent: agent_3, tick: 432}
  task_11: {agent: agent_6, tick: 117}
  task_12: {agent: agent_2, tick: 427}
  task_13: {agent: agent_1, tick: 105}
  task_14: {agent: agent_8, tick: 143}
  task_15: {agent: agent_8, tick: 424}
  task_16: {agent: agent_8, tick: 60}
  task_17: {agent: agent_0, tick: 114}
  task_18: {agent: agent_7, tick: 49}
  task_19: {agent: agent_7, tick: 380}
  task_20: {agent: agent_0, tick: 434}
  task_21: {agent: agent_2, tick: 297}
  task_22: {agent: agent_3, tick: 410}
  task_23: {agent: agent_0, tick: 76}
  task_24: {agent: agent_7, tick: 309}
  task_25: {agent: agent_8, tick: 107}
  task_26: {agent: agent_5, tick: 375}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 419}
  task_30: {agent: agent_9, tick: 331}
  task_31: {agent: agent_8, tick: 326}
  task_32: {agent: agent_9, tick: 302}
  task_33: {agent: agent_2, tick: 129}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 289}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_6, tick: 292}
  task_38: {agent: agent_1, tick: 434}
  task_39: {agent: agent_9, tick: 409}
  task_40: {agent: agent_9, tick: 65}
  task_41: {agent: agent_3, tick: 126}
  task_42: {agent: agent_2, tick: 61}
  task_43: {agent: agent_6, tick: 429}
  task_44: {agent: agent_5, tick: 423}
  task_45: {agent: agent_5, tick: 129}
  task_46: {agent: agent_7, tick: 92}
  task_47: {agent: agent_0, tick: 337}
  task_48: {agent: agent_1, tick: 370}
  task_49: {agent: agent_6, tick: 94}
wall_time_s: 0.170339554
