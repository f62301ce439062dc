mission: problem_1
approach: planner
seed: 111028
makespan_ticks: 380
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 71, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 53}
  task_1: {agent: agent_0, tick: 254}
  task_2: {agent: agent_2, tick: 218}
  task_3: {agent: agent_4, tick: 212}
  task_4: {agent: agent_4, tick: 322}
  task_5: {agent: agent_0, tick: 170}
  task_6: {agent: agent_6, tick: 276}
  task_7: {agent: agent_1, tick: 374}
  task_8: {agent: agent_5, tick: 233}
  task_9: {agent: agent_7, tick: 232}
  task_10: {agent: agent_3, tick: 378}
  task_11: {agent: agent_7, tick: 272}
  task_12: {agent: agent_5, tick: 282}
  task_13: {agent: agent_1, tick: 301}
  task_14: {agent: agent_3, tick: 298}
  task_15: {agent: agent_7, tick: 190}
  task_16: {agent: agent_3, tick: 247}
  task_17: {agent: agent_2, tick: 360}
  task_18: {agent: agent_7, tick: 349}
  task_19: {agent: agent_8, tick: 258}
  task_20: {agent: agent_9, tick: 294}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 357}
  task_23: {agent: agent_4, tick: 378}
  task_24: {agent: agent_8, tick: 186}
  task_25: {agent: agent_6, tick: 375}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 170}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_1, tick: 186}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_3, tick: 204}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 378}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 305}
  task_36: {agent: agent_0, tick: 379}
  task_37: {agent: agent_0, tick: 339}
  task_38: {agent: agent_0, tick: 225}
  task_39: {agent: agent_9, tick: 213}
  task_40: {agent: agent_9, tick: 361}
  task_41: {agent: agent_2, tick: 309}
  task_42: {agent: agent_6, tick: 206}
  task_43: {agent: agent_8, tick: 348}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 174}
  task_46: {agent: agent_6, tick: 147}
  task_47: {agent: agent_2, tick: 168}
  task_48: {agent: agent_4, tick: 287}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.256797131
