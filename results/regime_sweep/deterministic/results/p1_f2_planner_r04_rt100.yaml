mission: problem_1
approach: planner
seed: 112004
makespan_ticks: 604
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 78, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 272, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 227}
  task_1: {agent: agent_6, tick: 68}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_0, tick: 596}
  task_4: {agent: agent_0, tick: 36}
  task_5: {agent: agent_4, tick: 255}
  task_6: {agent: agent_2, tick: 500}
  task_7: {agent: agent_0, tick: 426}
  task_8: {agent: agent_6, tick: 221}
  task_9: {agent: agent_5, tick: 237}
  task_10: {agent: agent_3, tick: 491}
  task_11: {agent: agent_5, tick: 541}
  task_12: {agent: agent_3, tick: 603}
  task_13: {agent: agent_0, tick: 255}
  task_14: {agent: agent_7, tick: 222}
  task_15: {agent: agent_8, tick: 596}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 421}
  task_18: {agent: agent_7, tick: 481}
  task_19: {agent: agent_8, tick: 480}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_2, tick: 414}
  task_22: {agent: agent_3, tick: 469}
  task_23: {agent: agent_5, tick: 601}
  task_24: {agent: agent_8, tick: 408}
  task_25: {agent: agent_7, tick: 251}
  task_26: {agent: agent_4, tick: 492}
  task_27: {agent: agent_3, tick: 262}
  task_28: {agent: agent_4, tick: 569}
  task_29: {agent: agent_5, tick: 482}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_5, tick: 573}
  task_32: {agent: agent_0, tick: 519}
  task_33: {agent: agent_5, tick: 449}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 552}
  task_36: {agent: agent_2, tick: 594}
  task_37: {agent: agent_2, tick: 554}
  task_38: {agent: agent_4, tick: 225}
  task_39: {agent: agent_9, tick: 552}
  task_40: {agent: agent_0, tick: 208}
  task_41: {agent: agent_3, tick: 213}
  task_42: {agent: agent_9, tick: 212}
  task_43: {agent: agent_8, tick: 247}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_7, tick: 603}
  task_46: {agent: agent_7, tick: 525}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 430}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.278949365
