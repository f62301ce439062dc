mission: problem_1
approach: planner
seed: 112017
makespan_ticks: 566
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 229, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 509}
  task_1: {agent: agent_4, tick: 414}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_4, tick: 376}
  task_4: {agent: agent_6, tick: 371}
  task_5: {agent: agent_5, tick: 208}
  task_6: {agent: agent_5, tick: 475}
  task_7: {agent: agent_1, tick: 459}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_3, tick: 421}
  task_10: {agent: agent_6, tick: 529}
  task_11: {agent: agent_3, tick: 369}
  task_12: {agent: agent_5, tick: 425}
  task_13: {agent: agent_4, tick: 505}
  task_14: {agent: agent_6, tick: 501}
  task_15: {agent: agent_6, tick: 363}
  task_16: {agent: agent_3, tick: 319}
  task_17: {agent: agent_9, tick: 524}
  task_18: {agent: agent_3, tick: 467}
  task_19: {agent: agent_8, tick: 505}
  task_20: {agent: agent_0, tick: 463}
  task_21: {agent: agent_5, tick: 339}
  task_22: {agent: agent_5, tick: 554}
  task_23: {agent: agent_1, tick: 537}
  task_24: {agent: agent_8, tick: 434}
  task_25: {agent: agent_6, tick: 562}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 189}
  task_28: {agent: agent_4, tick: 211}
  task_29: {agent: agent_1, tick: 341}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 211}
  task_32: {agent: agent_0, tick: 368}
  task_33: {agent: agent_3, tick: 514}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 549}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 205}
  task_39: {agent: agent_0, tick: 563}
  task_40: {agent: agent_9, tick: 440}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 191}
  task_43: {agent: agent_8, tick: 378}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 565}
  task_46: {agent: agent_3, tick: 549}
  task_47: {agent: agent_9, tick: 352}
  task_48: {agent: agent_0, tick: 204}
  task_49: {agent: agent_6, tick: 415}
wall_time_s: 0.271133122
