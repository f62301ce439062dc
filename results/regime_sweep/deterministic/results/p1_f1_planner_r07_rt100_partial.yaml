mission: problem_1
approach: planner
seed: 111007
makespan_ticks: 441
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 81, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 228}
  task_1: {agent: agent_0, tick: 209}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 430}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_4, tick: 220}
  task_6: {agent: agent_3, tick: 258}
  task_7: {agent: agent_1, tick: 360}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 300}
  task_10: {agent: agent_5, tick: 435}
  task_11: {agent: agent_6, tick: 393}
  task_12: {agent: agent_3, tick: 320}
  task_13: {agent: agent_1, tick: 413}
  task_14: {agent: agent_8, tick: 440}
  task_15: {agent: agent_7, tick: 421}
  task_16: {agent: agent_7, tick: 309}
  task_17: {agent: agent_6, tick: 440}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_5, tick: 319}
  task_20: {agent: agent_9, tick: 342}
  task_21: {agent: agent_6, tick: 231}
  task_22: {agent: agent_5, tick: 414}
  task_23: {agent: agent_0, tick: 436}
  task_24: {agent: agent_8, tick: 222}
  task_25: {agent: agent_8, tick: 403}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_0, tick: 305}
  task_29: {agent: agent_4, tick: 348}
  task_30: {agent: agent_0, tick: 239}
  task_31: {agent: agent_6, tick: 374}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 278}
  task_34: {agent: agent_2, tick: 383}
  task_35: {agent: agent_2, tick: 257}
  task_36: {agent: agent_0, tick: 373}
  task_37: {agent: agent_2, tick: 323}
  task_38: {agent: agent_1, tick: 256}
  task_39: {agent: agent_9, tick: 260}
  task_40: {agent: agent_0, tick: 345}
  task_41: {agent: agent_2, tick: 439}
  task_42: {agent: agent_9, tick: 392}
  task_43: {agent: agent_7, tick: 251}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 367}
  task_46: {agent: agent_3, tick: 430}
  task_47: {agent: agent_9, tick: 440}
  task_48: {agent: agent_4, tick: 294}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.192291851
