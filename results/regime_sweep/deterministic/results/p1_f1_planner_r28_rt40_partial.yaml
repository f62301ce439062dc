mission: problem_1
approach: planner
seed: 111028
makespan_ticks: 360
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 71, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 53}
  task_1: {agent: agent_0, tick: 234}
  task_2: {agent: agent_2, tick: 198}
  task_3: {agent: agent_4, tick: 192}
  task_4: {agent: agent_4, tick: 302}
  task_5: {agent: agent_0, tick: 150}
  task_6: {agent: agent_6, tick: 256}
  task_7: {agent: agent_1, tick: 354}
  task_8: {agent: agent_5, tick: 213}
  task_9: {agent: agent_7, tick: 212}
  task_10: {agent: agent_3, tick: 358}
  task_11: {agent: agent_7, tick: 252}
  task_12: {agent: agent_5, tick: 262}
  task_13: {agent: agent_1, tick: 281}
  task_14: {agent: agent_3, tick: 278}
  task_15: {agent: agent_7, tick: 170}
  task_16: {agent: agent_3, tick: 227}
  task_17: {agent: agent_2, tick: 340}
  task_18: {agent: agent_7, tick: 329}
  task_19: {agent: agent_8, tick: 238}
  task_20: {agent: agent_9, tick: 274}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 337}
  task_23: {agent: agent_4, tick: 358}
  task_24: {agent: agent_8, tick: 166}
  task_25: {agent: agent_6, tick: 355}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 150}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_1, tick: 166}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_3, tick: 184}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 358}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 285}
  task_36: {agent: agent_0, tick: 359}
  task_37: {agent: agent_0, tick: 319}
  task_38: {agent: agent_0, tick: 205}
  task_39: {agent: agent_9, tick: 193}
  task_40: {agent: agent_9, tick: 341}
  task_41: {agent: agent_2, tick: 289}
  task_42: {agent: agent_6, tick: 186}
  task_43: {agent: agent_8, tick: 328}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 154}
  task_46: {agent: agent_6, tick: 127}
  task_47: {agent: agent_2, tick: 148}
  task_48: {agent: agent_4, tick: 267}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.199923221
