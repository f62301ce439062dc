mission: problem_1
approach: planner
seed: 112027
makespan_ticks: 444
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 96, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 309, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 387}
  task_1: {agent: agent_4, tick: 298}
  task_2: {agent: agent_9, tick: 207}
  task_3: {agent: agent_1, tick: 251}
  task_4: {agent: agent_1, tick: 287}
  task_5: {agent: agent_4, tick: 266}
  task_6: {agent: agent_5, tick: 166}
  task_7: {agent: agent_4, tick: 186}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_6, tick: 191}
  task_11: {agent: agent_3, tick: 93}
  task_12: {agent: agent_5, tick: 302}
  task_13: {agent: agent_3, tick: 250}
  task_14: {agent: agent_8, tick: 281}
  task_15: {agent: agent_7, tick: 288}
  task_16: {agent: agent_8, tick: 405}
  task_17: {agent: agent_2, tick: 276}
  task_18: {agent: agent_6, tick: 443}
  task_19: {agent: agent_5, tick: 248}
  task_20: {agent: agent_0, tick: 405}
  task_21: {agent: agent_2, tick: 86}
  task_22: {agent: agent_6, tick: 250}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 439}
  task_25: {agent: agent_8, tick: 362}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 433}
  task_28: {agent: agent_1, tick: 384}
  task_29: {agent: agent_1, tick: 169}
  task_30: {agent: agent_0, tick: 441}
  task_31: {agent: agent_3, tick: 75}
  task_32: {agent: agent_9, tick: 183}
  task_33: {agent: agent_2, tick: 171}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 391}
  task_36: {agent: agent_3, tick: 202}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_0, tick: 194}
  task_39: {agent: agent_9, tick: 395}
  task_40: {agent: agent_9, tick: 255}
  task_41: {agent: agent_2, tick: 384}
  task_42: {agent: agent_0, tick: 240}
  task_43: {agent: agent_7, tick: 210}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 411}
  task_46: {agent: agent_8, tick: 73}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_8, tick: 195}
wall_time_s: 0.253443106
