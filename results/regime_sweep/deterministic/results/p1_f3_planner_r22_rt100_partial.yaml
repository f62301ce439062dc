mission: problem_1
approach: planner
seed: 113022
makespan_ticks: 738
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 134, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_0, tick: 373, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 511, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_3, tick: 510}
  task_1: {agent: agent_4, tick: 272}
  task_2: {agent: agent_0, tick: 368}
  task_3: {agent: agent_1, tick: 733}
  task_4: {agent: agent_1, tick: 495}
  task_5: {agent: agent_4, tick: 729}
  task_6: {agent: agent_3, tick: 256}
  task_7: {agent: agent_3, tick: 308}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_8, tick: 128}
  task_10: {agent: agent_2, tick: 506}
  task_11: {agent: agent_7, tick: 728}
  task_12: {agent: agent_6, tick: 113}
  task_13: {agent: agent_3, tick: 100}
  task_14: {agent: agent_5, tick: 735}
  task_15: {agent: agent_7, tick: 688}
  task_16: {agent: agent_7, tick: 299}
  task_17: {agent: agent_0, tick: 658}
  task_18: {agent: agent_8, tick: 88}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_0, tick: 328}
  task_21: {agent: agent_2, tick: 86}
  task_22: {agent: agent_3, tick: 737}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 289}
  task_25: {agent: agent_7, tick: 346}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_5, tick: 512}
  task_28: {agent: agent_4, tick: 646}
  task_29: {agent: agent_1, tick: 652}
  task_30: {agent: agent_9, tick: 85}
  task_31: {agent: agent_8, tick: 288}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 284}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 337}
  task_36: {agent: agent_1, tick: 322}
  task_37: {agent: agent_2, tick: 685}
  task_38: {agent: agent_4, tick: 335}
  task_39: {agent: agent_9, tick: 288}
  task_40: {agent: agent_6, tick: 341}
  task_41: {agent: agent_5, tick: 655}
  task_42: {agent: agent_0, tick: 112}
  task_43: {agent: agent_6, tick: 304}
  task_44: {agent: agent_8, tick: 729}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_8, tick: 667}
  task_47: {agent: agent_2, tick: 116}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.336640903
