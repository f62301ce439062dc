mission: problem_1
approach: planner
seed: 113019
makespan_ticks: 624
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 116, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_4, tick: 244, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 401, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 623}
  task_1: {agent: agent_1, tick: 332}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 235}
  task_4: {agent: agent_1, tick: 106}
  task_5: {agent: agent_1, tick: 373}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_3, tick: 374}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_5, tick: 209}
  task_11: {agent: agent_8, tick: 97}
  task_12: {agent: agent_2, tick: 107}
  task_13: {agent: agent_6, tick: 229}
  task_14: {agent: agent_7, tick: 481}
  task_15: {agent: agent_6, tick: 89}
  task_16: {agent: agent_8, tick: 563}
  task_17: {agent: agent_2, tick: 621}
  task_18: {agent: agent_7, tick: 107}
  task_19: {agent: agent_8, tick: 375}
  task_20: {agent: agent_9, tick: 517}
  task_21: {agent: agent_5, tick: 503}
  task_22: {agent: agent_6, tick: 362}
  task_23: {agent: agent_2, tick: 515}
  task_24: {agent: agent_8, tick: 497}
  task_25: {agent: agent_7, tick: 511}
  task_26: {agent: agent_3, tick: 565}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_2, tick: 392}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 620}
  task_32: {agent: agent_9, tick: 104}
  task_33: {agent: agent_6, tick: 572}
  task_34: {agent: agent_3, tick: 89}
  task_35: {agent: agent_3, tick: 478}
  task_36: {agent: agent_3, tick: 225}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_5, tick: 579}
  task_39: {agent: agent_2, tick: 234}
  task_40: {agent: agent_6, tick: 396}
  task_41: {agent: agent_2, tick: 570}
  task_42: {agent: agent_9, tick: 354}
  task_43: {agent: agent_7, tick: 355}
  task_44: {agent: agent_7, tick: 209}
  task_45: {agent: agent_3, tick: 623}
  task_46: {agent: agent_7, tick: 53}
  task_47: {agent: agent_9, tick: 581}
  task_48: {agent: agent_0, tick: 100}
  task_49: {agent: agent_8, tick: 74}
wall_time_s: 0.317574994
