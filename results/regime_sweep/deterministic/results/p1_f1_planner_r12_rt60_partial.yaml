mission: problem_1
approach: planner
seed: 111012
makespan_ticks: 431
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 111, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 255}
  task_1: {agent: agent_1, tick: 311}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_4, tick: 349}
  task_4: {agent: agent_0, tick: 26}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_2, tick: 94}
  task_7: {agent: agent_1, tick: 401}
  task_8: {agent: agent_2, tick: 351}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_5, tick: 430}
  task_11: {agent: agent_3, tick: 277}
  task_12: {agent: agent_3, tick: 109}
  task_13: {agent: agent_2, tick: 251}
  task_14: {agent: agent_8, tick: 294}
  task_15: {agent: agent_7, tick: 240}
  task_16: {agent: agent_3, tick: 370}
  task_17: {agent: agent_9, tick: 420}
  task_18: {agent: agent_7, tick: 83}
  task_19: {agent: agent_8, tick: 221}
  task_20: {agent: agent_9, tick: 252}
  task_21: {agent: agent_5, tick: 266}
  task_22: {agent: agent_5, tick: 408}
  task_23: {agent: agent_0, tick: 82}
  task_24: {agent: agent_8, tick: 417}
  task_25: {agent: agent_8, tick: 324}
  task_26: {agent: agent_4, tick: 426}
  task_27: {agent: agent_3, tick: 336}
  task_28: {agent: agent_1, tick: 249}
  task_29: {agent: agent_6, tick: 366}
  task_30: {agent: agent_0, tick: 235}
  task_31: {agent: agent_6, tick: 292}
  task_32: {agent: agent_9, tick: 338}
  task_33: {agent: agent_6, tick: 414}
  task_34: {agent: agent_3, tick: 406}
  task_35: {agent: agent_2, tick: 188}
  task_36: {agent: agent_6, tick: 233}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_2, tick: 418}
  task_39: {agent: agent_0, tick: 429}
  task_40: {agent: agent_2, tick: 46}
  task_41: {agent: agent_6, tick: 110}
  task_42: {agent: agent_0, tick: 361}
  task_43: {agent: agent_7, tick: 352}
  task_44: {agent: agent_7, tick: 273}
  task_45: {agent: agent_7, tick: 422}
  task_46: {agent: agent_5, tick: 216}
  task_47: {agent: agent_0, tick: 301}
  task_48: {agent: agent_5, tick: 107}
  task_49: {agent: agent_3, tick: 255}
wall_time_s: 0.662730374
