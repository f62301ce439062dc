mission: problem_1
approach: planner
seed: 112003
makespan_ticks: 474
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 87, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 198, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 159}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_1, tick: 378}
  task_4: {agent: agent_0, tick: 370}
  task_5: {agent: agent_1, tick: 422}
  task_6: {agent: agent_2, tick: 252}
  task_7: {agent: agent_1, tick: 177}
  task_8: {agent: agent_5, tick: 75}
  task_9: {agent: agent_8, tick: 319}
  task_10: {agent: agent_3, tick: 401}
  task_11: {agent: agent_7, tick: 187}
  task_12: {agent: agent_2, tick: 333}
  task_13: {agent: agent_3, tick: 70}
  task_14: {agent: agent_8, tick: 444}
  task_15: {agent: agent_8, tick: 277}
  task_16: {agent: agent_8, tick: 393}
  task_17: {agent: agent_6, tick: 153}
  task_18: {agent: agent_5, tick: 397}
  task_19: {agent: agent_7, tick: 412}
  task_20: {agent: agent_9, tick: 188}
  task_21: {agent: agent_5, tick: 349}
  task_22: {agent: agent_3, tick: 461}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 341}
  task_25: {agent: agent_3, tick: 140}
  task_26: {agent: agent_5, tick: 187}
  task_27: {agent: agent_3, tick: 295}
  task_28: {agent: agent_1, tick: 275}
  task_29: {agent: agent_5, tick: 418}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_7, tick: 240}
  task_32: {agent: agent_0, tick: 347}
  task_33: {agent: agent_5, tick: 291}
  task_34: {agent: agent_3, tick: 239}
  task_35: {agent: agent_2, tick: 282}
  task_36: {agent: agent_3, tick: 352}
  task_37: {agent: agent_0, tick: 433}
  task_38: {agent: agent_0, tick: 165}
  task_39: {agent: agent_9, tick: 382}
  task_40: {agent: agent_0, tick: 451}
  task_41: {agent: agent_2, tick: 449}
  task_42: {agent: agent_0, tick: 271}
  task_43: {agent: agent_8, tick: 158}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 473}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_9, tick: 290}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.68631582
