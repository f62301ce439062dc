mission: problem_1
approach: planner
seed: 111001
makespan_ticks: 379
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 116, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 109}
  task_1: {agent: agent_4, tick: 77}
  task_2: {agent: agent_9, tick: 162}
  task_3: {agent: agent_1, tick: 271}
  task_4: {agent: agent_0, tick: 305}
  task_5: {agent: agent_1, tick: 376}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_6, tick: 186}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 253}
  task_10: {agent: agent_2, tick: 369}
  task_11: {agent: agent_8, tick: 293}
  task_12: {agent: agent_6, tick: 378}
  task_13: {agent: agent_6, tick: 239}
  task_14: {agent: agent_8, tick: 376}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 213}
  task_19: {agent: agent_7, tick: 261}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_2, tick: 206}
  task_22: {agent: agent_2, tick: 347}
  task_23: {agent: agent_4, tick: 357}
  task_24: {agent: agent_6, tick: 327}
  task_25: {agent: agent_7, tick: 340}
  task_26: {agent: agent_4, tick: 215}
  task_27: {agent: agent_3, tick: 113}
  task_28: {agent: agent_0, tick: 223}
  task_29: {agent: agent_5, tick: 313}
  task_30: {agent: agent_9, tick: 178}
  task_31: {agent: agent_3, tick: 364}
  task_32: {agent: agent_0, tick: 369}
  task_33: {agent: agent_5, tick: 361}
  task_34: {agent: agent_3, tick: 58}
  task_35: {agent: agent_6, tick: 289}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 294}
  task_38: {agent: agent_1, tick: 346}
  task_39: {agent: agent_9, tick: 372}
  task_40: {agent: agent_0, tick: 263}
  task_41: {agent: agent_5, tick: 231}
  task_42: {agent: agent_9, tick: 304}
  task_43: {agent: agent_8, tick: 112}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 256}
  task_46: {agent: agent_5, tick: 39}
  task_47: {agent: agent_9, tick: 244}
  task_48: {agent: agent_1, tick: 192}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.176186562
