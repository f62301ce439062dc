mission: problem_1
approach: planner
seed: 113013
makespan_ticks: 599
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 126, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 229, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 343, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 529}
  task_1: {agent: agent_6, tick: 27}
  task_2: {agent: agent_9, tick: 581}
  task_3: {agent: agent_4, tick: 568}
  task_4: {agent: agent_6, tick: 64}
  task_5: {agent: agent_0, tick: 208}
  task_6: {agent: agent_5, tick: 213}
  task_7: {agent: agent_4, tick: 341}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_6, tick: 598}
  task_11: {agent: agent_6, tick: 106}
  task_12: {agent: agent_5, tick: 125}
  task_13: {agent: agent_2, tick: 581}
  task_14: {agent: agent_6, tick: 518}
  task_15: {agent: agent_8, tick: 116}
  task_16: {agent: agent_6, tick: 467}
  task_17: {agent: agent_9, tick: 520}
  task_18: {agent: agent_3, tick: 469}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_0, tick: 596}
  task_21: {agent: agent_3, tick: 213}
  task_22: {agent: agent_6, tick: 576}
  task_23: {agent: agent_4, tick: 95}
  task_24: {agent: agent_3, tick: 594}
  task_25: {agent: agent_8, tick: 596}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_3, tick: 490}
  task_30: {agent: agent_0, tick: 291}
  task_31: {agent: agent_8, tick: 515}
  task_32: {agent: agent_9, tick: 213}
  task_33: {agent: agent_2, tick: 309}
  task_34: {agent: agent_2, tick: 507}
  task_35: {agent: agent_2, tick: 102}
  task_36: {agent: agent_1, tick: 114}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_4, tick: 480}
  task_39: {agent: agent_0, tick: 469}
  task_40: {agent: agent_9, tick: 437}
  task_41: {agent: agent_2, tick: 465}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_8, tick: 224}
  task_44: {agent: agent_6, tick: 330}
  task_45: {agent: agent_8, tick: 339}
  task_46: {agent: agent_3, tick: 285}
  task_47: {agent: agent_0, tick: 120}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_8, tick: 471}
wall_time_s: 0.32881663
