mission: problem_1
approach: planner
seed: 112024
makespan_ticks: 379
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 83, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 196, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 298}
  task_1: {agent: agent_1, tick: 176}
  task_2: {agent: agent_0, tick: 292}
  task_3: {agent: agent_4, tick: 329}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_4, tick: 374}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_0, tick: 78}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_7, tick: 314}
  task_10: {agent: agent_3, tick: 78}
  task_11: {agent: agent_5, tick: 260}
  task_12: {agent: agent_2, tick: 378}
  task_13: {agent: agent_4, tick: 141}
  task_14: {agent: agent_3, tick: 347}
  task_15: {agent: agent_7, tick: 272}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_2, tick: 170}
  task_18: {agent: agent_8, tick: 355}
  task_19: {agent: agent_7, tick: 148}
  task_20: {agent: agent_0, tick: 182}
  task_21: {agent: agent_2, tick: 293}
  task_22: {agent: agent_3, tick: 146}
  task_23: {agent: agent_5, tick: 237}
  task_24: {agent: agent_3, tick: 284}
  task_25: {agent: agent_3, tick: 181}
  task_26: {agent: agent_1, tick: 376}
  task_27: {agent: agent_5, tick: 362}
  task_28: {agent: agent_0, tick: 354}
  task_29: {agent: agent_4, tick: 248}
  task_30: {agent: agent_9, tick: 240}
  task_31: {agent: agent_5, tick: 185}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 328}
  task_34: {agent: agent_6, tick: 193}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_6, tick: 143}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 253}
  task_39: {agent: agent_9, tick: 156}
  task_40: {agent: agent_2, tick: 75}
  task_41: {agent: agent_5, tick: 313}
  task_42: {agent: agent_0, tick: 256}
  task_43: {agent: agent_8, tick: 162}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 268}
  task_46: {agent: agent_7, tick: 374}
  task_47: {agent: agent_6, tick: 366}
  task_48: {agent: agent_1, tick: 156}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.456700845
