mission: problem_1
approach: planner
seed: 113002
makespan_ticks: 620
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 93, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_0, tick: 225, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 369, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 607}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_9, tick: 156}
  task_3: {agent: agent_1, tick: 335}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_5, tick: 575}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_1, tick: 183}
  task_8: {agent: agent_2, tick: 308}
  task_9: {agent: agent_8, tick: 196}
  task_10: {agent: agent_6, tick: 430}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_3, tick: 335}
  task_14: {agent: agent_7, tick: 587}
  task_15: {agent: agent_7, tick: 369}
  task_16: {agent: agent_6, tick: 335}
  task_17: {agent: agent_9, tick: 338}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 514}
  task_20: {agent: agent_0, tick: 330}
  task_21: {agent: agent_5, tick: 471}
  task_22: {agent: agent_6, tick: 490}
  task_23: {agent: agent_5, tick: 209}
  task_24: {agent: agent_8, tick: 338}
  task_25: {agent: agent_3, tick: 473}
  task_26: {agent: agent_1, tick: 549}
  task_27: {agent: agent_6, tick: 619}
  task_28: {agent: agent_1, tick: 452}
  task_29: {agent: agent_2, tick: 491}
  task_30: {agent: agent_2, tick: 173}
  task_31: {agent: agent_8, tick: 577}
  task_32: {agent: agent_9, tick: 217}
  task_33: {agent: agent_5, tick: 517}
  task_34: {agent: agent_6, tick: 564}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_4, tick: 489}
  task_37: {agent: agent_4, tick: 212}
  task_38: {agent: agent_0, tick: 192}
  task_39: {agent: agent_6, tick: 190}
  task_40: {agent: agent_9, tick: 463}
  task_41: {agent: agent_5, tick: 309}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 184}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 469}
  task_46: {agent: agent_3, tick: 172}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_8, tick: 157}
wall_time_s: 0.328486412
