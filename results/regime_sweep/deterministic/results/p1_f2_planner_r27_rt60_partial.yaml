mission: problem_1
approach: planner
seed: 112027
makespan_ticks: 484
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 96, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 329, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 427}
  task_1: {agent: agent_4, tick: 318}
  task_2: {agent: agent_9, tick: 227}
  task_3: {agent: agent_1, tick: 271}
  task_4: {agent: agent_1, tick: 307}
  task_5: {agent: agent_4, tick: 286}
  task_6: {agent: agent_5, tick: 186}
  task_7: {agent: agent_4, tick: 206}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_6, tick: 211}
  task_11: {agent: agent_3, tick: 93}
  task_12: {agent: agent_5, tick: 322}
  task_13: {agent: agent_3, tick: 270}
  task_14: {agent: agent_8, tick: 301}
  task_15: {agent: agent_7, tick: 308}
  task_16: {agent: agent_8, tick: 445}
  task_17: {agent: agent_2, tick: 296}
  task_18: {agent: agent_6, tick: 483}
  task_19: {agent: agent_5, tick: 268}
  task_20: {agent: agent_0, tick: 445}
  task_21: {agent: agent_2, tick: 86}
  task_22: {agent: agent_6, tick: 270}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 479}
  task_25: {agent: agent_8, tick: 402}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 473}
  task_28: {agent: agent_1, tick: 424}
  task_29: {agent: agent_1, tick: 189}
  task_30: {agent: agent_0, tick: 481}
  task_31: {agent: agent_3, tick: 75}
  task_32: {agent: agent_9, tick: 203}
  task_33: {agent: agent_2, tick: 191}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 431}
  task_36: {agent: agent_3, tick: 222}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_0, tick: 214}
  task_39: {agent: agent_9, tick: 435}
  task_40: {agent: agent_9, tick: 275}
  task_41: {agent: agent_2, tick: 424}
  task_42: {agent: agent_0, tick: 260}
  task_43: {agent: agent_7, tick: 230}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 451}
  task_46: {agent: agent_8, tick: 73}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_8, tick: 215}
wall_time_s: 0.25955779
