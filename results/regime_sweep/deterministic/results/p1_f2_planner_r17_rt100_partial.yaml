mission: problem_1
approach: planner
seed: 112017
makespan_ticks: 579
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 233, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 232}
  task_1: {agent: agent_2, tick: 215}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_5, tick: 465}
  task_4: {agent: agent_5, tick: 374}
  task_5: {agent: agent_0, tick: 483}
  task_6: {agent: agent_6, tick: 387}
  task_7: {agent: agent_1, tick: 484}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 454}
  task_10: {agent: agent_3, tick: 525}
  task_11: {agent: agent_8, tick: 560}
  task_12: {agent: agent_5, tick: 228}
  task_13: {agent: agent_4, tick: 434}
  task_14: {agent: agent_3, tick: 445}
  task_15: {agent: agent_8, tick: 412}
  task_16: {agent: agent_6, tick: 214}
  task_17: {agent: agent_9, tick: 448}
  task_18: {agent: agent_8, tick: 501}
  task_19: {agent: agent_7, tick: 517}
  task_20: {agent: agent_2, tick: 555}
  task_21: {agent: agent_6, tick: 493}
  task_22: {agent: agent_3, tick: 503}
  task_23: {agent: agent_5, tick: 567}
  task_24: {agent: agent_7, tick: 446}
  task_25: {agent: agent_3, tick: 559}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 372}
  task_28: {agent: agent_4, tick: 518}
  task_29: {agent: agent_5, tick: 502}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 212}
  task_32: {agent: agent_9, tick: 544}
  task_33: {agent: agent_6, tick: 566}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 386}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 380}
  task_39: {agent: agent_2, tick: 473}
  task_40: {agent: agent_0, tick: 565}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_0, tick: 451}
  task_43: {agent: agent_8, tick: 232}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 578}
  task_46: {agent: agent_6, tick: 517}
  task_47: {agent: agent_0, tick: 390}
  task_48: {agent: agent_2, tick: 404}
  task_49: {agent: agent_7, tick: 353}
wall_time_s: 0.34606982
