mission: problem_1
approach: planner
seed: 112020
makespan_ticks: 398
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 85, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 269, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 324}
  task_1: {agent: agent_1, tick: 212}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_5, tick: 250}
  task_4: {agent: agent_4, tick: 135}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_4, tick: 339}
  task_8: {agent: agent_2, tick: 181}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_2, tick: 371}
  task_11: {agent: agent_5, tick: 355}
  task_12: {agent: agent_2, tick: 229}
  task_13: {agent: agent_4, tick: 212}
  task_14: {agent: agent_7, tick: 216}
  task_15: {agent: agent_3, tick: 180}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_9, tick: 338}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 397}
  task_20: {agent: agent_0, tick: 201}
  task_21: {agent: agent_6, tick: 264}
  task_22: {agent: agent_2, tick: 349}
  task_23: {agent: agent_5, tick: 381}
  task_24: {agent: agent_7, tick: 325}
  task_25: {agent: agent_7, tick: 179}
  task_26: {agent: agent_1, tick: 344}
  task_27: {agent: agent_3, tick: 262}
  task_28: {agent: agent_3, tick: 390}
  task_29: {agent: agent_5, tick: 169}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 375}
  task_32: {agent: agent_0, tick: 84}
  task_33: {agent: agent_6, tick: 328}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 394}
  task_38: {agent: agent_0, tick: 381}
  task_39: {agent: agent_9, tick: 159}
  task_40: {agent: agent_9, tick: 237}
  task_41: {agent: agent_3, tick: 324}
  task_42: {agent: agent_0, tick: 251}
  task_43: {agent: agent_6, tick: 174}
  task_44: {agent: agent_8, tick: 310}
  task_45: {agent: agent_8, tick: 201}
  task_46: {agent: agent_8, tick: 123}
  task_47: {agent: agent_6, tick: 366}
  task_48: {agent: agent_1, tick: 192}
  task_49: {agent: agent_5, tick: 333}
wall_time_s: 0.309910824
