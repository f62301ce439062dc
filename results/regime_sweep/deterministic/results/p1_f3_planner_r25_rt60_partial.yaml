mission: problem_1
approach: planner
seed: 113025
makespan_ticks: 678
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 97, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_5, tick: 312, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 406, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 239}
  task_1: {agent: agent_2, tick: 222}
  task_2: {agent: agent_2, tick: 653}
  task_3: {agent: agent_4, tick: 527}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_5, tick: 278}
  task_6: {agent: agent_6, tick: 538}
  task_7: {agent: agent_1, tick: 301}
  task_8: {agent: agent_2, tick: 200}
  task_9: {agent: agent_6, tick: 83}
  task_10: {agent: agent_3, tick: 383}
  task_11: {agent: agent_7, tick: 47}
  task_12: {agent: agent_3, tick: 537}
  task_13: {agent: agent_3, tick: 238}
  task_14: {agent: agent_8, tick: 87}
  task_15: {agent: agent_7, tick: 260}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 280}
  task_18: {agent: agent_8, tick: 611}
  task_19: {agent: agent_7, tick: 555}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_3, tick: 631}
  task_22: {agent: agent_3, tick: 299}
  task_23: {agent: agent_4, tick: 603}
  task_24: {agent: agent_8, tick: 269}
  task_25: {agent: agent_8, tick: 175}
  task_26: {agent: agent_4, tick: 294}
  task_27: {agent: agent_6, tick: 630}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_7, tick: 79}
  task_32: {agent: agent_9, tick: 528}
  task_33: {agent: agent_3, tick: 677}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 277}
  task_36: {agent: agent_1, tick: 224}
  task_37: {agent: agent_6, tick: 232}
  task_38: {agent: agent_0, tick: 76}
  task_39: {agent: agent_2, tick: 591}
  task_40: {agent: agent_9, tick: 263}
  task_41: {agent: agent_6, tick: 674}
  task_42: {agent: agent_9, tick: 191}
  task_43: {agent: agent_8, tick: 536}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_5, tick: 556}
  task_46: {agent: agent_8, tick: 654}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 232}
  task_49: {agent: agent_7, tick: 179}
wall_time_s: 0.446506599
