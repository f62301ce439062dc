mission: problem_1
approach: planner
seed: 113023
makespan_ticks: 479
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 196, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_4, tick: 299, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 347, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 468}
  task_1: {agent: agent_0, tick: 237}
  task_2: {agent: agent_0, tick: 175}
  task_3: {agent: agent_0, tick: 87}
  task_4: {agent: agent_6, tick: 176}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_2, tick: 94}
  task_7: {agent: agent_2, tick: 71}
  task_8: {agent: agent_2, tick: 193}
  task_9: {agent: agent_7, tick: 430}
  task_10: {agent: agent_5, tick: 232}
  task_11: {agent: agent_7, tick: 378}
  task_12: {agent: agent_3, tick: 298}
  task_13: {agent: agent_2, tick: 464}
  task_14: {agent: agent_5, tick: 268}
  task_15: {agent: agent_8, tick: 154}
  task_16: {agent: agent_5, tick: 135}
  task_17: {agent: agent_9, tick: 401}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 150}
  task_20: {agent: agent_9, tick: 148}
  task_21: {agent: agent_6, tick: 278}
  task_22: {agent: agent_2, tick: 422}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 79}
  task_25: {agent: agent_5, tick: 182}
  task_26: {agent: agent_0, tick: 449}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_1, tick: 104}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_7, tick: 341}
  task_32: {agent: agent_0, tick: 151}
  task_33: {agent: agent_6, tick: 402}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 124}
  task_36: {agent: agent_3, tick: 478}
  task_37: {agent: agent_4, tick: 177}
  task_38: {agent: agent_1, tick: 423}
  task_39: {agent: agent_2, tick: 268}
  task_40: {agent: agent_9, tick: 456}
  task_41: {agent: agent_6, tick: 125}
  task_42: {agent: agent_9, tick: 250}
  task_43: {agent: agent_3, tick: 418}
  task_44: {agent: agent_7, tick: 253}
  task_45: {agent: agent_3, tick: 247}
  task_46: {agent: agent_6, tick: 335}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_1, tick: 289}
  task_49: {agent: agent_7, tick: 468}
wall_time_s: 0.311139634
