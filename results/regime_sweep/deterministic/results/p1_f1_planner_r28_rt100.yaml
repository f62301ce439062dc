mission: problem_1
approach: planner
seed: 111028
makespan_ticks: 439
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 71, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 53}
  task_1: {agent: agent_6, tick: 269}
  task_2: {agent: agent_2, tick: 289}
  task_3: {agent: agent_4, tick: 252}
  task_4: {agent: agent_2, tick: 304}
  task_5: {agent: agent_4, tick: 421}
  task_6: {agent: agent_5, tick: 351}
  task_7: {agent: agent_6, tick: 359}
  task_8: {agent: agent_5, tick: 273}
  task_9: {agent: agent_7, tick: 212}
  task_10: {agent: agent_5, tick: 431}
  task_11: {agent: agent_8, tick: 379}
  task_12: {agent: agent_2, tick: 379}
  task_13: {agent: agent_1, tick: 435}
  task_14: {agent: agent_5, tick: 404}
  task_15: {agent: agent_8, tick: 300}
  task_16: {agent: agent_8, tick: 429}
  task_17: {agent: agent_9, tick: 256}
  task_18: {agent: agent_7, tick: 259}
  task_19: {agent: agent_7, tick: 430}
  task_20: {agent: agent_9, tick: 428}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_6, tick: 438}
  task_23: {agent: agent_1, tick: 214}
  task_24: {agent: agent_7, tick: 358}
  task_25: {agent: agent_3, tick: 328}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 426}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_1, tick: 282}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_8, tick: 361}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 201}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 317}
  task_36: {agent: agent_3, tick: 280}
  task_37: {agent: agent_1, tick: 383}
  task_38: {agent: agent_4, tick: 391}
  task_39: {agent: agent_2, tick: 430}
  task_40: {agent: agent_9, tick: 311}
  task_41: {agent: agent_3, tick: 215}
  task_42: {agent: agent_6, tick: 246}
  task_43: {agent: agent_8, tick: 222}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 214}
  task_46: {agent: agent_6, tick: 187}
  task_47: {agent: agent_2, tick: 239}
  task_48: {agent: agent_4, tick: 327}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.91937221
