mission: problem_1
approach: planner
seed: 112028
makespan_ticks: 588
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 101, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_6, tick: 400, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 535}
  task_1: {agent: agent_1, tick: 364}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 343}
  task_4: {agent: agent_4, tick: 380}
  task_5: {agent: agent_4, tick: 100}
  task_6: {agent: agent_5, tick: 263}
  task_7: {agent: agent_1, tick: 251}
  task_8: {agent: agent_5, tick: 543}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_3, tick: 309}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_0, tick: 391}
  task_14: {agent: agent_8, tick: 527}
  task_15: {agent: agent_6, tick: 573}
  task_16: {agent: agent_8, tick: 81}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_5, tick: 354}
  task_19: {agent: agent_8, tick: 308}
  task_20: {agent: agent_0, tick: 299}
  task_21: {agent: agent_6, tick: 300}
  task_22: {agent: agent_2, tick: 278}
  task_23: {agent: agent_0, tick: 575}
  task_24: {agent: agent_8, tick: 366}
  task_25: {agent: agent_3, tick: 102}
  task_26: {agent: agent_1, tick: 343}
  task_27: {agent: agent_2, tick: 539}
  task_28: {agent: agent_0, tick: 84}
  task_29: {agent: agent_4, tick: 531}
  task_30: {agent: agent_9, tick: 557}
  task_31: {agent: agent_3, tick: 290}
  task_32: {agent: agent_9, tick: 279}
  task_33: {agent: agent_6, tick: 346}
  task_34: {agent: agent_2, tick: 353}
  task_35: {agent: agent_5, tick: 587}
  task_36: {agent: agent_3, tick: 547}
  task_37: {agent: agent_3, tick: 384}
  task_38: {agent: agent_4, tick: 256}
  task_39: {agent: agent_9, tick: 371}
  task_40: {agent: agent_0, tick: 511}
  task_41: {agent: agent_2, tick: 584}
  task_42: {agent: agent_6, tick: 235}
  task_43: {agent: agent_7, tick: 361}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 271}
  task_46: {agent: agent_6, tick: 65}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.249997924
