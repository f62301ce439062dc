mission: problem_1
approach: planner
seed: 113017
makespan_ticks: 557
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 146, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 277, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 434, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 249}
  task_1: {agent: agent_1, tick: 130}
  task_2: {agent: agent_9, tick: 225}
  task_3: {agent: agent_0, tick: 267}
  task_4: {agent: agent_5, tick: 556}
  task_5: {agent: agent_0, tick: 52}
  task_6: {agent: agent_2, tick: 120}
  task_7: {agent: agent_1, tick: 524}
  task_8: {agent: agent_5, tick: 243}
  task_9: {agent: agent_7, tick: 356}
  task_10: {agent: agent_3, tick: 366}
  task_11: {agent: agent_8, tick: 365}
  task_12: {agent: agent_6, tick: 242}
  task_13: {agent: agent_3, tick: 508}
  task_14: {agent: agent_8, tick: 213}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_7, tick: 132}
  task_17: {agent: agent_2, tick: 403}
  task_18: {agent: agent_7, tick: 528}
  task_19: {agent: agent_6, tick: 103}
  task_20: {agent: agent_9, tick: 530}
  task_21: {agent: agent_6, tick: 408}
  task_22: {agent: agent_3, tick: 426}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 98}
  task_25: {agent: agent_8, tick: 242}
  task_26: {agent: agent_1, tick: 372}
  task_27: {agent: agent_2, tick: 249}
  task_28: {agent: agent_5, tick: 382}
  task_29: {agent: agent_6, tick: 489}
  task_30: {agent: agent_2, tick: 69}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 537}
  task_34: {agent: agent_2, tick: 499}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_3, tick: 552}
  task_37: {agent: agent_5, tick: 524}
  task_38: {agent: agent_5, tick: 60}
  task_39: {agent: agent_9, tick: 371}
  task_40: {agent: agent_2, tick: 535}
  task_41: {agent: agent_2, tick: 352}
  task_42: {agent: agent_0, tick: 98}
  task_43: {agent: agent_3, tick: 237}
  task_44: {agent: agent_7, tick: 253}
  task_45: {agent: agent_5, tick: 112}
  task_46: {agent: agent_7, tick: 417}
  task_47: {agent: agent_6, tick: 358}
  task_48: {agent: agent_4, tick: 118}
  task_49: {agent: agent_8, tick: 89}
wall_time_s: 0.309073705
