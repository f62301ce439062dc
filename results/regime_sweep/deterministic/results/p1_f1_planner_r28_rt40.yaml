mission: problem_1
approach: planner
seed: 111028
makespan_ticks: 379
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 71, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 53}
  task_1: {agent: agent_6, tick: 209}
  task_2: {agent: agent_2, tick: 229}
  task_3: {agent: agent_4, tick: 192}
  task_4: {agent: agent_2, tick: 244}
  task_5: {agent: agent_4, tick: 361}
  task_6: {agent: agent_5, tick: 291}
  task_7: {agent: agent_6, tick: 299}
  task_8: {agent: agent_5, tick: 213}
  task_9: {agent: agent_7, tick: 152}
  task_10: {agent: agent_5, tick: 371}
  task_11: {agent: agent_8, tick: 319}
  task_12: {agent: agent_2, tick: 319}
  task_13: {agent: agent_1, tick: 375}
  task_14: {agent: agent_5, tick: 344}
  task_15: {agent: agent_8, tick: 240}
  task_16: {agent: agent_8, tick: 369}
  task_17: {agent: agent_9, tick: 196}
  task_18: {agent: agent_7, tick: 199}
  task_19: {agent: agent_7, tick: 370}
  task_20: {agent: agent_9, tick: 368}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_6, tick: 378}
  task_23: {agent: agent_1, tick: 154}
  task_24: {agent: agent_7, tick: 298}
  task_25: {agent: agent_3, tick: 268}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 366}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_1, tick: 222}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_8, tick: 301}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 141}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 257}
  task_36: {agent: agent_3, tick: 220}
  task_37: {agent: agent_1, tick: 323}
  task_38: {agent: agent_4, tick: 331}
  task_39: {agent: agent_2, tick: 370}
  task_40: {agent: agent_9, tick: 251}
  task_41: {agent: agent_3, tick: 155}
  task_42: {agent: agent_6, tick: 186}
  task_43: {agent: agent_8, tick: 162}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 154}
  task_46: {agent: agent_6, tick: 127}
  task_47: {agent: agent_2, tick: 179}
  task_48: {agent: agent_4, tick: 267}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.179543643
