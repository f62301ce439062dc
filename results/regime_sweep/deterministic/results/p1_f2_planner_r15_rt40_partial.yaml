mission: problem_1
approach: planner
seed: 112015
makespan_ticks: 444
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 110, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_6, tick: 256, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 371}
  task_1: {agent: agent_4, tick: 441}
  task_2: {agent: agent_2, tick: 180}
  task_3: {agent: agent_4, tick: 252}
  task_4: {agent: agent_2, tick: 41}
  task_5: {agent: agent_1, tick: 433}
  task_6: {agent: agent_3, tick: 72}
  task_7: {agent: agent_5, tick: 439}
  task_8: {agent: agent_5, tick: 255}
  task_9: {agent: agent_6, tick: 236}
  task_10: {agent: agent_3, tick: 433}
  task_11: {agent: agent_8, tick: 305}
  task_12: {agent: agent_5, tick: 197}
  task_13: {agent: agent_3, tick: 180}
  task_14: {agent: agent_7, tick: 414}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_8, tick: 208}
  task_17: {agent: agent_2, tick: 442}
  task_18: {agent: agent_7, tick: 177}
  task_19: {agent: agent_8, tick: 438}
  task_20: {agent: agent_9, tick: 359}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 411}
  task_23: {agent: agent_1, tick: 228}
  task_24: {agent: agent_7, tick: 351}
  task_25: {agent: agent_7, tick: 443}
  task_26: {agent: agent_1, tick: 388}
  task_27: {agent: agent_6, tick: 408}
  task_28: {agent: agent_4, tick: 378}
  task_29: {agent: agent_0, tick: 242}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_6, tick: 441}
  task_32: {agent: agent_9, tick: 226}
  task_33: {agent: agent_6, tick: 180}
  task_34: {agent: agent_2, tick: 372}
  task_35: {agent: agent_5, tick: 108}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_0, tick: 427}
  task_39: {agent: agent_9, tick: 413}
  task_40: {agent: agent_2, tick: 83}
  task_41: {agent: agent_6, tick: 360}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_5, tick: 371}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 1.035552518
