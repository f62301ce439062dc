mission: problem_1
approach: adaptive
seed: 113002
makespan_ticks: 542
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 93, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_0, tick: 205, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 329, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 432}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_9, tick: 136}
  task_3: {agent: agent_1, tick: 295}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_4, tick: 380}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_1, tick: 163}
  task_8: {agent: agent_2, tick: 268}
  task_9: {agent: agent_8, tick: 176}
  task_10: {agent: agent_6, tick: 352}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_3, tick: 295}
  task_14: {agent: agent_7, tick: 408}
  task_15: {agent: agent_7, tick: 329}
  task_16: {agent: agent_6, tick: 295}
  task_17: {agent: agent_9, tick: 298}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_8, tick: 369}
  task_20: {agent: agent_0, tick: 290}
  task_21: {agent: agent_5, tick: 393}
  task_22: {agent: agent_6, tick: 412}
  task_23: {agent: agent_5, tick: 189}
  task_24: {agent: agent_8, tick: 298}
  task_25: {agent: agent_7, tick: 437}
  task_26: {agent: agent_4, tick: 334}
  task_27: {agent: agent_6, tick: 541}
  task_28: {agent: agent_1, tick: 374}
  task_29: {agent: agent_1, tick: 431}
  task_30: {agent: agent_2, tick: 153}
  task_31: {agent: agent_3, tick: 371}
  task_32: {agent: agent_9, tick: 197}
  task_33: {agent: agent_5, tick: 439}
  task_34: {agent: agent_6, tick: 486}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_3, tick: 434}
  task_37: {agent: agent_4, tick: 192}
  task_38: {agent: agent_0, tick: 172}
  task_39: {agent: agent_6, tick: 170}
  task_40: {agent: agent_0, tick: 357}
  task_41: {agent: agent_5, tick: 269}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 164}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 429}
  task_46: {agent: agent_3, tick: 152}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_8, tick: 137}
wall_time_s: 0.257123716
