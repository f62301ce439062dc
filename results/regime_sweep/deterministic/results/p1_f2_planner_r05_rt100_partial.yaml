mission: problem_1
approach: planner
seed: 112005
makespan_ticks: 560
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 281, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 497}
  task_1: {agent: agent_4, tick: 218}
  task_2: {agent: agent_9, tick: 277}
  task_3: {agent: agent_1, tick: 559}
  task_4: {agent: agent_0, tick: 390}
  task_5: {agent: agent_1, tick: 477}
  task_6: {agent: agent_3, tick: 244}
  task_7: {agent: agent_4, tick: 496}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_6, tick: 418}
  task_10: {agent: agent_3, tick: 551}
  task_11: {agent: agent_8, tick: 273}
  task_12: {agent: agent_2, tick: 437}
  task_13: {agent: agent_4, tick: 549}
  task_14: {agent: agent_3, tick: 471}
  task_15: {agent: agent_5, tick: 227}
  task_16: {agent: agent_5, tick: 421}
  task_17: {agent: agent_6, tick: 489}
  task_18: {agent: agent_7, tick: 524}
  task_19: {agent: agent_7, tick: 276}
  task_20: {agent: agent_2, tick: 236}
  task_21: {agent: agent_6, tick: 217}
  task_22: {agent: agent_3, tick: 530}
  task_23: {agent: agent_6, tick: 505}
  task_24: {agent: agent_8, tick: 555}
  task_25: {agent: agent_8, tick: 461}
  task_26: {agent: agent_1, tick: 230}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 279}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_5, tick: 506}
  task_32: {agent: agent_9, tick: 253}
  task_33: {agent: agent_6, tick: 264}
  task_34: {agent: agent_5, tick: 457}
  task_35: {agent: agent_2, tick: 554}
  task_36: {agent: agent_0, tick: 454}
  task_37: {agent: agent_0, tick: 505}
  task_38: {agent: agent_0, tick: 241}
  task_39: {agent: agent_9, tick: 528}
  task_40: {agent: agent_9, tick: 426}
  task_41: {agent: agent_5, tick: 550}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 219}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 437}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_1, tick: 437}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.652569107
