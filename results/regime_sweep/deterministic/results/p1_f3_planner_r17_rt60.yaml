mission: problem_1
approach: planner
seed: 113017
makespan_ticks: 617
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 146, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 297, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 474, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 269}
  task_1: {agent: agent_1, tick: 130}
  task_2: {agent: agent_9, tick: 245}
  task_3: {agent: agent_0, tick: 287}
  task_4: {agent: agent_5, tick: 616}
  task_5: {agent: agent_0, tick: 52}
  task_6: {agent: agent_2, tick: 120}
  task_7: {agent: agent_1, tick: 584}
  task_8: {agent: agent_5, tick: 263}
  task_9: {agent: agent_7, tick: 396}
  task_10: {agent: agent_3, tick: 406}
  task_11: {agent: agent_8, tick: 405}
  task_12: {agent: agent_6, tick: 262}
  task_13: {agent: agent_3, tick: 568}
  task_14: {agent: agent_8, tick: 233}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_7, tick: 132}
  task_17: {agent: agent_2, tick: 443}
  task_18: {agent: agent_7, tick: 588}
  task_19: {agent: agent_6, tick: 103}
  task_20: {agent: agent_9, tick: 590}
  task_21: {agent: agent_6, tick: 448}
  task_22: {agent: agent_3, tick: 466}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 98}
  task_25: {agent: agent_8, tick: 262}
  task_26: {agent: agent_1, tick: 412}
  task_27: {agent: agent_2, tick: 269}
  task_28: {agent: agent_5, tick: 422}
  task_29: {agent: agent_6, tick: 549}
  task_30: {agent: agent_2, tick: 69}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 597}
  task_34: {agent: agent_2, tick: 559}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_3, tick: 612}
  task_37: {agent: agent_5, tick: 584}
  task_38: {agent: agent_5, tick: 60}
  task_39: {agent: agent_9, tick: 411}
  task_40: {agent: agent_2, tick: 595}
  task_41: {agent: agent_2, tick: 392}
  task_42: {agent: agent_0, tick: 98}
  task_43: {agent: agent_3, tick: 257}
  task_44: {agent: agent_7, tick: 273}
  task_45: {agent: agent_5, tick: 112}
  task_46: {agent: agent_7, tick: 457}
  task_47: {agent: agent_6, tick: 398}
  task_48: {agent: agent_4, tick: 118}
  task_49: {agent: agent_8, tick: 89}
wall_time_s: 0.309790587
