mission: problem_1
approach: planner
seed: 111022
makespan_ticks: 396
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 164, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_6, tick: 59}
  task_1: {agent: agent_4, tick: 77}
  task_2: {agent: agent_0, tick: 272}
  task_3: {agent: agent_4, tick: 334}
  task_4: {agent: agent_0, tick: 253}
  task_5: {agent: agent_0, tick: 52}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_1, tick: 274}
  task_8: {agent: agent_3, tick: 316}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_2, tick: 308}
  task_11: {agent: agent_7, tick: 329}
  task_12: {agent: agent_6, tick: 153}
  task_13: {agent: agent_1, tick: 127}
  task_14: {agent: agent_8, tick: 335}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_7, tick: 379}
  task_17: {agent: agent_9, tick: 139}
  task_18: {agent: agent_8, tick: 109}
  task_19: {agent: agent_6, tick: 354}
  task_20: {agent: agent_9, tick: 384}
  task_21: {agent: agent_3, tick: 395}
  task_22: {agent: agent_5, tick: 149}
  task_23: {agent: agent_1, tick: 391}
  task_24: {agent: agent_5, tick: 304}
  task_25: {agent: agent_8, tick: 364}
  task_26: {agent: agent_0, tick: 343}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_3, tick: 162}
  task_29: {agent: agent_4, tick: 253}
  task_30: {agent: agent_0, tick: 366}
  task_31: {agent: agent_8, tick: 255}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 87}
  task_34: {agent: agent_2, tick: 390}
  task_35: {agent: agent_6, tick: 393}
  task_36: {agent: agent_1, tick: 328}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_0, tick: 108}
  task_39: {agent: agent_6, tick: 280}
  task_40: {agent: agent_9, tick: 267}
  task_41: {agent: agent_3, tick: 97}
  task_42: {agent: agent_0, tick: 154}
  task_43: {agent: agent_7, tick: 275}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_6, tick: 103}
  task_46: {agent: agent_5, tick: 384}
  task_47: {agent: agent_2, tick: 125}
  task_48: {agent: agent_4, tick: 140}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.168086257
