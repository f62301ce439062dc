mission: problem_1
approach: planner
seed: 113002
makespan_ticks: 800
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 93, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_0, tick: 285, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 489, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 787}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_9, tick: 216}
  task_3: {agent: agent_1, tick: 455}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_5, tick: 755}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_1, tick: 243}
  task_8: {agent: agent_2, tick: 428}
  task_9: {agent: agent_8, tick: 256}
  task_10: {agent: agent_6, tick: 610}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_3, tick: 455}
  task_14: {agent: agent_7, tick: 767}
  task_15: {agent: agent_7, tick: 489}
  task_16: {agent: agent_6, tick: 455}
  task_17: {agent: agent_9, tick: 458}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 694}
  task_20: {agent: agent_0, tick: 450}
  task_21: {agent: agent_5, tick: 651}
  task_22: {agent: agent_6, tick: 670}
  task_23: {agent: agent_5, tick: 269}
  task_24: {agent: agent_8, tick: 458}
  task_25: {agent: agent_3, tick: 653}
  task_26: {agent: agent_1, tick: 729}
  task_27: {agent: agent_6, tick: 799}
  task_28: {agent: agent_1, tick: 632}
  task_29: {agent: agent_2, tick: 671}
  task_30: {agent: agent_2, tick: 233}
  task_31: {agent: agent_8, tick: 757}
  task_32: {agent: agent_9, tick: 277}
  task_33: {agent: agent_5, tick: 697}
  task_34: {agent: agent_6, tick: 744}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_4, tick: 669}
  task_37: {agent: agent_4, tick: 272}
  task_38: {agent: agent_0, tick: 252}
  task_39: {agent: agent_6, tick: 250}
  task_40: {agent: agent_9, tick: 643}
  task_41: {agent: agent_5, tick: 429}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 244}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 649}
  task_46: {agent: agent_3, tick: 232}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_8, tick: 217}
wall_time_s: 0.33874361
