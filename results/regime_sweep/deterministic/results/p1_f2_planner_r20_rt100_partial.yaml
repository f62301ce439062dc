mission: problem_1
approach: planner
seed: 112020
makespan_ticks: 558
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 85, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 349, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 484}
  task_1: {agent: agent_1, tick: 292}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_5, tick: 330}
  task_4: {agent: agent_4, tick: 215}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_4, tick: 499}
  task_8: {agent: agent_2, tick: 261}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_2, tick: 531}
  task_11: {agent: agent_5, tick: 515}
  task_12: {agent: agent_2, tick: 309}
  task_13: {agent: agent_4, tick: 292}
  task_14: {agent: agent_7, tick: 296}
  task_15: {agent: agent_3, tick: 260}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_9, tick: 498}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 557}
  task_20: {agent: agent_0, tick: 281}
  task_21: {agent: agent_6, tick: 344}
  task_22: {agent: agent_2, tick: 509}
  task_23: {agent: agent_5, tick: 541}
  task_24: {agent: agent_7, tick: 485}
  task_25: {agent: agent_7, tick: 259}
  task_26: {agent: agent_1, tick: 504}
  task_27: {agent: agent_3, tick: 342}
  task_28: {agent: agent_3, tick: 550}
  task_29: {agent: agent_5, tick: 249}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 535}
  task_32: {agent: agent_0, tick: 84}
  task_33: {agent: agent_6, tick: 488}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 554}
  task_38: {agent: agent_0, tick: 541}
  task_39: {agent: agent_9, tick: 239}
  task_40: {agent: agent_9, tick: 317}
  task_41: {agent: agent_3, tick: 484}
  task_42: {agent: agent_0, tick: 331}
  task_43: {agent: agent_6, tick: 254}
  task_44: {agent: agent_8, tick: 470}
  task_45: {agent: agent_8, tick: 281}
  task_46: {agent: agent_8, tick: 203}
  task_47: {agent: agent_6, tick: 526}
  task_48: {agent: agent_1, tick: 272}
  task_49: {agent: agent_5, tick: 493}
wall_time_s: 0.580748538
