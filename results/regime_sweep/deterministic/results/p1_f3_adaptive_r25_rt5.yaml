mission: problem_1
approach: adaptive
seed: 113025
makespan_ticks: 470
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 97, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 249, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 338, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 2, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 431}
  task_1: {agent: agent_5, tick: 372}
  task_2: {agent: agent_2, tick: 238}
  task_3: {agent: agent_1, tick: 187}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_4, tick: 146}
  task_6: {agent: agent_5, tick: 157}
  task_7: {agent: agent_4, tick: 428}
  task_8: {agent: agent_2, tick: 145}
  task_9: {agent: agent_6, tick: 83}
  task_10: {agent: agent_5, tick: 265}
  task_11: {agent: agent_7, tick: 47}
  task_12: {agent: agent_2, tick: 194}
  task_13: {agent: agent_4, tick: 355}
  task_14: {agent: agent_8, tick: 87}
  task_15: {agent: agent_7, tick: 367}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 423}
  task_18: {agent: agent_7, tick: 428}
  task_19: {agent: agent_8, tick: 392}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_5, tick: 445}
  task_22: {agent: agent_5, tick: 237}
  task_23: {agent: agent_0, tick: 385}
  task_24: {agent: agent_8, tick: 321}
  task_25: {agent: agent_8, tick: 120}
  task_26: {agent: agent_1, tick: 373}
  task_27: {agent: agent_6, tick: 218}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_7, tick: 79}
  task_32: {agent: agent_9, tick: 213}
  task_33: {agent: agent_2, tick: 316}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 327}
  task_36: {agent: agent_4, tick: 307}
  task_37: {agent: agent_0, tick: 198}
  task_38: {agent: agent_0, tick: 76}
  task_39: {agent: agent_9, tick: 376}
  task_40: {agent: agent_0, tick: 321}
  task_41: {agent: agent_6, tick: 170}
  task_42: {agent: agent_9, tick: 136}
  task_43: {agent: agent_8, tick: 232}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 226}
  task_46: {agent: agent_5, tick: 469}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_1, tick: 310}
  task_49: {agent: agent_7, tick: 124}
wall_time_s: 0.262659473
