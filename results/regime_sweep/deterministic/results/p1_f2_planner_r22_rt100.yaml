mission: problem_1
approach: planner
seed: 112022
makespan_ticks: 592
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 116, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 326, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 587}
  task_1: {agent: agent_4, tick: 581}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 485}
  task_4: {agent: agent_1, tick: 304}
  task_5: {agent: agent_6, tick: 260}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_1, tick: 266}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 252}
  task_10: {agent: agent_2, tick: 92}
  task_11: {agent: agent_8, tick: 456}
  task_12: {agent: agent_5, tick: 274}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_3, tick: 292}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 588}
  task_17: {agent: agent_0, tick: 563}
  task_18: {agent: agent_8, tick: 299}
  task_19: {agent: agent_7, tick: 476}
  task_20: {agent: agent_0, tick: 100}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 490}
  task_23: {agent: agent_0, tick: 525}
  task_24: {agent: agent_7, tick: 271}
  task_25: {agent: agent_3, tick: 321}
  task_26: {agent: agent_1, tick: 529}
  task_27: {agent: agent_5, tick: 508}
  task_28: {agent: agent_4, tick: 251}
  task_29: {agent: agent_5, tick: 591}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_3, tick: 86}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 535}
  task_34: {agent: agent_3, tick: 564}
  task_35: {agent: agent_5, tick: 308}
  task_36: {agent: agent_3, tick: 248}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_6, tick: 316}
  task_39: {agent: agent_0, tick: 285}
  task_40: {agent: agent_0, tick: 461}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_6, tick: 467}
  task_43: {agent: agent_8, tick: 551}
  task_44: {agent: agent_8, tick: 113}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_6, tick: 572}
  task_48: {agent: agent_4, tick: 561}
  task_49: {agent: agent_7, tick: 573}
wall_time_s: 0.300631793
