mission: problem_1
approach: planner
seed: 112020
makespan_ticks: 378
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 85, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 259, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 304}
  task_1: {agent: agent_1, tick: 202}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_5, tick: 240}
  task_4: {agent: agent_4, tick: 125}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_4, tick: 319}
  task_8: {agent: agent_2, tick: 171}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_2, tick: 351}
  task_11: {agent: agent_5, tick: 335}
  task_12: {agent: agent_2, tick: 219}
  task_13: {agent: agent_4, tick: 202}
  task_14: {agent: agent_7, tick: 206}
  task_15: {agent: agent_3, tick: 170}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_9, tick: 318}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 377}
  task_20: {agent: agent_0, tick: 191}
  task_21: {agent: agent_6, tick: 254}
  task_22: {agent: agent_2, tick: 329}
  task_23: {agent: agent_5, tick: 361}
  task_24: {agent: agent_7, tick: 305}
  task_25: {agent: agent_7, tick: 169}
  task_26: {agent: agent_1, tick: 324}
  task_27: {agent: agent_3, tick: 252}
  task_28: {agent: agent_3, tick: 370}
  task_29: {agent: agent_5, tick: 159}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 355}
  task_32: {agent: agent_0, tick: 84}
  task_33: {agent: agent_6, tick: 308}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 374}
  task_38: {agent: agent_0, tick: 361}
  task_39: {agent: agent_9, tick: 149}
  task_40: {agent: agent_9, tick: 227}
  task_41: {agent: agent_3, tick: 304}
  task_42: {agent: agent_0, tick: 241}
  task_43: {agent: agent_6, tick: 164}
  task_44: {agent: agent_8, tick: 290}
  task_45: {agent: agent_8, tick: 191}
  task_46: {agent: agent_8, tick: 113}
  task_47: {agent: agent_6, tick: 346}
  task_48: {agent: agent_1, tick: 182}
  task_49: {agent: agent_5, tick: 313}
wall_time_s: 0.325290138
