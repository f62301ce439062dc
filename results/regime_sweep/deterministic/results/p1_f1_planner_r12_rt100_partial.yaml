mission: problem_1
approach: planner
seed: 111012
makespan_ticks: 471
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 111, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 295}
  task_1: {agent: agent_1, tick: 351}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_4, tick: 389}
  task_4: {agent: agent_0, tick: 26}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_2, tick: 94}
  task_7: {agent: agent_1, tick: 441}
  task_8: {agent: agent_2, tick: 391}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_5, tick: 470}
  task_11: {agent: agent_3, tick: 317}
  task_12: {agent: agent_3, tick: 109}
  task_13: {agent: agent_2, tick: 291}
  task_14: {agent: agent_8, tick: 334}
  task_15: {agent: agent_7, tick: 280}
  task_16: {agent: agent_3, tick: 410}
  task_17: {agent: agent_9, tick: 460}
  task_18: {agent: agent_7, tick: 83}
  task_19: {agent: agent_8, tick: 261}
  task_20: {agent: agent_9, tick: 292}
  task_21: {agent: agent_5, tick: 306}
  task_22: {agent: agent_5, tick: 448}
  task_23: {agent: agent_0, tick: 82}
  task_24: {agent: agent_8, tick: 457}
  task_25: {agent: agent_8, tick: 364}
  task_26: {agent: agent_4, tick: 466}
  task_27: {agent: agent_3, tick: 376}
  task_28: {agent: agent_1, tick: 289}
  task_29: {agent: agent_6, tick: 406}
  task_30: {agent: agent_0, tick: 275}
  task_31: {agent: agent_6, tick: 332}
  task_32: {agent: agent_9, tick: 378}
  task_33: {agent: agent_6, tick: 454}
  task_34: {agent: agent_3, tick: 446}
  task_35: {agent: agent_2, tick: 228}
  task_36: {agent: agent_6, tick: 273}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_2, tick: 458}
  task_39: {agent: agent_0, tick: 469}
  task_40: {agent: agent_2, tick: 46}
  task_41: {agent: agent_6, tick: 110}
  task_42: {agent: agent_0, tick: 401}
  task_43: {agent: agent_7, tick: 392}
  task_44: {agent: agent_7, tick: 313}
  task_45: {agent: agent_7, tick: 462}
  task_46: {agent: agent_5, tick: 256}
  task_47: {agent: agent_0, tick: 341}
  task_48: {agent: agent_5, tick: 107}
  task_49: {agent: agent_3, tick: 295}
wall_time_s: 0.179978737
