mission: problem_1
approach: planner
seed: 113015
makespan_ticks: 480
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 148, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 289, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 365, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 290}
  task_1: {agent: agent_1, tick: 240}
  task_2: {agent: agent_9, tick: 170}
  task_3: {agent: agent_4, tick: 462}
  task_4: {agent: agent_1, tick: 194}
  task_5: {agent: agent_0, tick: 240}
  task_6: {agent: agent_5, tick: 479}
  task_7: {agent: agent_4, tick: 225}
  task_8: {agent: agent_6, tick: 201}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_2, tick: 120}
  task_11: {agent: agent_3, tick: 182}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_2, tick: 346}
  task_14: {agent: agent_8, tick: 440}
  task_15: {agent: agent_3, tick: 434}
  task_16: {agent: agent_3, tick: 285}
  task_17: {agent: agent_0, tick: 97}
  task_18: {agent: agent_5, tick: 188}
  task_19: {agent: agent_5, tick: 425}
  task_20: {agent: agent_2, tick: 471}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_2, tick: 207}
  task_23: {agent: agent_3, tick: 128}
  task_24: {agent: agent_8, tick: 265}
  task_25: {agent: agent_8, tick: 404}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 121}
  task_29: {agent: agent_0, tick: 176}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_3, tick: 214}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 135}
  task_34: {agent: agent_3, tick: 261}
  task_35: {agent: agent_6, tick: 245}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_2, tick: 278}
  task_38: {agent: agent_0, tick: 438}
  task_39: {agent: agent_9, tick: 253}
  task_40: {agent: agent_9, tick: 365}
  task_41: {agent: agent_3, tick: 97}
  task_42: {agent: agent_0, tick: 286}
  task_43: {agent: agent_8, tick: 209}
  task_44: {agent: agent_5, tick: 231}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_5, tick: 87}
  task_47: {agent: agent_9, tick: 112}
  task_48: {agent: agent_6, tick: 107}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.310181595
