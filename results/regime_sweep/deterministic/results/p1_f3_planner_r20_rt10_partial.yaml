mission: problem_1
approach: planner
seed: 113020
makespan_ticks: 409
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 76, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 186, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_2, tick: 267, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 312}
  task_1: {agent: agent_0, tick: 341}
  task_2: {agent: agent_9, tick: 267}
  task_3: {agent: agent_4, tick: 393}
  task_4: {agent: agent_6, tick: 329}
  task_5: {agent: agent_4, tick: 311}
  task_6: {agent: agent_6, tick: 235}
  task_7: {agent: agent_4, tick: 136}
  task_8: {agent: agent_5, tick: 180}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_2, tick: 157}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_2, tick: 352}
  task_14: {agent: agent_8, tick: 347}
  task_15: {agent: agent_6, tick: 391}
  task_16: {agent: agent_8, tick: 256}
  task_17: {agent: agent_9, tick: 361}
  task_18: {agent: agent_3, tick: 113}
  task_19: {agent: agent_7, tick: 246}
  task_20: {agent: agent_0, tick: 252}
  task_21: {agent: agent_5, tick: 268}
  task_22: {agent: agent_2, tick: 135}
  task_23: {agent: agent_3, tick: 213}
  task_24: {agent: agent_7, tick: 403}
  task_25: {agent: agent_8, tick: 311}
  task_26: {agent: agent_1, tick: 261}
  task_27: {agent: agent_3, tick: 358}
  task_28: {agent: agent_1, tick: 403}
  task_29: {agent: agent_1, tick: 326}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_8, tick: 116}
  task_32: {agent: agent_9, tick: 243}
  task_33: {agent: agent_5, tick: 350}
  task_34: {agent: agent_2, tick: 261}
  task_35: {agent: agent_5, tick: 110}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_0, tick: 135}
  task_38: {agent: agent_4, tick: 259}
  task_39: {agent: agent_0, tick: 404}
  task_40: {agent: agent_6, tick: 123}
  task_41: {agent: agent_3, tick: 402}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 347}
  task_44: {agent: agent_5, tick: 408}
  task_45: {agent: agent_7, tick: 117}
  task_46: {agent: agent_5, tick: 301}
  task_47: {agent: agent_9, tick: 122}
  task_48: {agent: agent_1, tick: 181}
  task_49: {agent: agent_3, tick: 171}
wall_time_s: 0.338424649
