mission: problem_1
approach: adaptive
seed: 113025
makespan_ticks: 513
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 97, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_5, tick: 257, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 296, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 184}
  task_1: {agent: agent_2, tick: 167}
  task_2: {agent: agent_2, tick: 488}
  task_3: {agent: agent_4, tick: 362}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_5, tick: 223}
  task_6: {agent: agent_6, tick: 373}
  task_7: {agent: agent_1, tick: 246}
  task_8: {agent: agent_2, tick: 145}
  task_9: {agent: agent_6, tick: 83}
  task_10: {agent: agent_3, tick: 273}
  task_11: {agent: agent_7, tick: 47}
  task_12: {agent: agent_3, tick: 372}
  task_13: {agent: agent_3, tick: 183}
  task_14: {agent: agent_8, tick: 87}
  task_15: {agent: agent_7, tick: 205}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 225}
  task_18: {agent: agent_8, tick: 446}
  task_19: {agent: agent_7, tick: 390}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_3, tick: 466}
  task_22: {agent: agent_3, tick: 244}
  task_23: {agent: agent_4, tick: 438}
  task_24: {agent: agent_8, tick: 214}
  task_25: {agent: agent_8, tick: 120}
  task_26: {agent: agent_4, tick: 239}
  task_27: {agent: agent_6, tick: 465}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_7, tick: 79}
  task_32: {agent: agent_9, tick: 363}
  task_33: {agent: agent_3, tick: 512}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 222}
  task_36: {agent: agent_1, tick: 169}
  task_37: {agent: agent_6, tick: 177}
  task_38: {agent: agent_0, tick: 76}
  task_39: {agent: agent_2, tick: 426}
  task_40: {agent: agent_9, tick: 208}
  task_41: {agent: agent_6, tick: 509}
  task_42: {agent: agent_9, tick: 136}
  task_43: {agent: agent_8, tick: 371}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_5, tick: 391}
  task_46: {agent: agent_8, tick: 489}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 177}
  task_49: {agent: agent_7, tick: 124}
wall_time_s: 0.37565494
