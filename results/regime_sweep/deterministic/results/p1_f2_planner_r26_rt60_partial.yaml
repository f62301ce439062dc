mission: problem_1
approach: planner
seed: 112026
makespan_ticks: 520
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 85, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 315, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 85}
  task_1: {agent: agent_0, tick: 198}
  task_2: {agent: agent_2, tick: 60}
  task_3: {agent: agent_4, tick: 278}
  task_4: {agent: agent_2, tick: 41}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_5, tick: 253}
  task_7: {agent: agent_0, tick: 287}
  task_8: {agent: agent_2, tick: 418}
  task_9: {agent: agent_8, tick: 177}
  task_10: {agent: agent_3, tick: 456}
  task_11: {agent: agent_6, tick: 289}
  task_12: {agent: agent_2, tick: 467}
  task_13: {agent: agent_4, tick: 443}
  task_14: {agent: agent_3, tick: 261}
  task_15: {agent: agent_7, tick: 434}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 504}
  task_18: {agent: agent_8, tick: 224}
  task_19: {agent: agent_8, tick: 452}
  task_20: {agent: agent_9, tick: 300}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 434}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_5, tick: 218}
  task_25: {agent: agent_3, tick: 290}
  task_26: {agent: agent_0, tick: 487}
  task_27: {agent: agent_2, tick: 234}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 197}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_0, tick: 72}
  task_33: {agent: agent_6, tick: 214}
  task_34: {agent: agent_6, tick: 453}
  task_35: {agent: agent_3, tick: 199}
  task_36: {agent: agent_5, tick: 409}
  task_37: {agent: agent_5, tick: 308}
  task_38: {agent: agent_1, tick: 255}
  task_39: {agent: agent_2, tick: 519}
  task_40: {agent: agent_9, tick: 65}
  task_41: {agent: agent_6, tick: 410}
  task_42: {agent: agent_9, tick: 228}
  task_43: {agent: agent_7, tick: 249}
  task_44: {agent: agent_5, tick: 516}
  task_45: {agent: agent_8, tick: 315}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_6, tick: 168}
  task_48: {agent: agent_1, tick: 431}
  task_49: {agent: agent_5, tick: 472}
wall_time_s: 0.248413407
