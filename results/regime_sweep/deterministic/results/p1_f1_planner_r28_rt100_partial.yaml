mission: problem_1
approach: planner
seed: 111028
makespan_ticks: 420
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 71, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 53}
  task_1: {agent: agent_0, tick: 294}
  task_2: {agent: agent_2, tick: 258}
  task_3: {agent: agent_4, tick: 252}
  task_4: {agent: agent_4, tick: 362}
  task_5: {agent: agent_0, tick: 210}
  task_6: {agent: agent_6, tick: 316}
  task_7: {agent: agent_1, tick: 414}
  task_8: {agent: agent_5, tick: 273}
  task_9: {agent: agent_7, tick: 272}
  task_10: {agent: agent_3, tick: 418}
  task_11: {agent: agent_7, tick: 312}
  task_12: {agent: agent_5, tick: 322}
  task_13: {agent: agent_1, tick: 341}
  task_14: {agent: agent_3, tick: 338}
  task_15: {agent: agent_7, tick: 230}
  task_16: {agent: agent_3, tick: 287}
  task_17: {agent: agent_2, tick: 400}
  task_18: {agent: agent_7, tick: 389}
  task_19: {agent: agent_8, tick: 298}
  task_20: {agent: agent_9, tick: 334}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 397}
  task_23: {agent: agent_4, tick: 418}
  task_24: {agent: agent_8, tick: 226}
  task_25: {agent: agent_6, tick: 415}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 210}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_1, tick: 226}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_3, tick: 244}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 418}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 345}
  task_36: {agent: agent_0, tick: 419}
  task_37: {agent: agent_0, tick: 379}
  task_38: {agent: agent_0, tick: 265}
  task_39: {agent: agent_9, tick: 253}
  task_40: {agent: agent_9, tick: 401}
  task_41: {agent: agent_2, tick: 349}
  task_42: {agent: agent_6, tick: 246}
  task_43: {agent: agent_8, tick: 388}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 214}
  task_46: {agent: agent_6, tick: 187}
  task_47: {agent: agent_2, tick: 208}
  task_48: {agent: agent_4, tick: 327}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 1.379355367
