mission: problem_1
approach: adaptive
seed: 113025
makespan_ticks: 618
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 97, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_5, tick: 292, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 366, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 219}
  task_1: {agent: agent_2, tick: 202}
  task_2: {agent: agent_2, tick: 593}
  task_3: {agent: agent_4, tick: 467}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_5, tick: 258}
  task_6: {agent: agent_6, tick: 478}
  task_7: {agent: agent_1, tick: 281}
  task_8: {agent: agent_2, tick: 180}
  task_9: {agent: agent_6, tick: 83}
  task_10: {agent: agent_3, tick: 343}
  task_11: {agent: agent_7, tick: 47}
  task_12: {agent: agent_3, tick: 477}
  task_13: {agent: agent_3, tick: 218}
  task_14: {agent: agent_8, tick: 87}
  task_15: {agent: agent_7, tick: 240}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 260}
  task_18: {agent: agent_8, tick: 551}
  task_19: {agent: agent_7, tick: 495}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_3, tick: 571}
  task_22: {agent: agent_3, tick: 279}
  task_23: {agent: agent_4, tick: 543}
  task_24: {agent: agent_8, tick: 249}
  task_25: {agent: agent_8, tick: 155}
  task_26: {agent: agent_4, tick: 274}
  task_27: {agent: agent_6, tick: 570}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_7, tick: 79}
  task_32: {agent: agent_9, tick: 468}
  task_33: {agent: agent_3, tick: 617}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 257}
  task_36: {agent: agent_1, tick: 204}
  task_37: {agent: agent_6, tick: 212}
  task_38: {agent: agent_0, tick: 76}
  task_39: {agent: agent_2, tick: 531}
  task_40: {agent: agent_9, tick: 243}
  task_41: {agent: agent_6, tick: 614}
  task_42: {agent: agent_9, tick: 171}
  task_43: {agent: agent_8, tick: 476}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_5, tick: 496}
  task_46: {agent: agent_8, tick: 594}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 212}
  task_49: {agent: agent_7, tick: 159}
wall_time_s: 0.368583308
