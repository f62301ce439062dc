mission: problem_1
approach: planner
seed: 113001
makespan_ticks: 575
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 137, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_3, tick: 351, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 432, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 549}
  task_1: {agent: agent_5, tick: 82}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_1, tick: 256}
  task_4: {agent: agent_6, tick: 35}
  task_5: {agent: agent_4, tick: 338}
  task_6: {agent: agent_2, tick: 245}
  task_7: {agent: agent_4, tick: 127}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_7, tick: 512}
  task_10: {agent: agent_2, tick: 120}
  task_11: {agent: agent_8, tick: 339}
  task_12: {agent: agent_3, tick: 526}
  task_13: {agent: agent_5, tick: 334}
  task_14: {agent: agent_7, tick: 233}
  task_15: {agent: agent_6, tick: 97}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 526}
  task_18: {agent: agent_7, tick: 351}
  task_19: {agent: agent_8, tick: 247}
  task_20: {agent: agent_0, tick: 331}
  task_21: {agent: agent_6, tick: 242}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_8, tick: 574}
  task_25: {agent: agent_5, tick: 431}
  task_26: {agent: agent_4, tick: 569}
  task_27: {agent: agent_3, tick: 270}
  task_28: {agent: agent_0, tick: 73}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_9, tick: 266}
  task_31: {agent: agent_3, tick: 219}
  task_32: {agent: agent_9, tick: 93}
  task_33: {agent: agent_2, tick: 522}
  task_34: {agent: agent_3, tick: 58}
  task_35: {agent: agent_3, tick: 350}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_5, tick: 282}
  task_38: {agent: agent_4, tick: 309}
  task_39: {agent: agent_6, tick: 556}
  task_40: {agent: agent_0, tick: 214}
  task_41: {agent: agent_3, tick: 114}
  task_42: {agent: agent_9, tick: 231}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_7, tick: 546}
  task_45: {agent: agent_6, tick: 345}
  task_46: {agent: agent_6, tick: 267}
  task_47: {agent: agent_2, tick: 337}
  task_48: {agent: agent_1, tick: 332}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.337846903
