mission: problem_2
approach: adaptive
seed: 122013
makespan_ticks: 667
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 362, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_8, tick: 544, repaired_by: agents, cause: injected, kind: partial, capability: camera}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 206}
  task_1: {agent: agent_1, tick: 317}
  task_2: {agent: agent_6, tick: 391}
  task_3: {agent: agent_2, tick: 415}
  task_4: {agent: agent_7, tick: 521}
  task_5: {agent: agent_6, tick: 355}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 250}
  task_8: {agent: agent_0, tick: 207}
  task_9: {agent: agent_1, tick: 266}
  task_10: {agent: agent_1, tick: 217}
  task_11: {agent: agent_5, tick: 228}
  task_12: {agent: agent_9, tick: 83}
  task_13: {agent: agent_0, tick: 579}
  task_14: {agent: agent_2, tick: 379}
  task_15: {agent: agent_8, tick: 67}
  task_16: {agent: agent_3, tick: 362}
  task_17: {agent: agent_1, tick: 121}
  task_18: {agent: agent_0, tick: 666}
  task_19: {agent: agent_4, tick: 338}
  task_20: {agent: agent_9, tick: 329}
  task_21: {agent: agent_8, tick: 619}
  task_22: {agent: agent_9, tick: 467}
  task_23: {agent: agent_7, tick: 370}
  task_24: {agent: agent_1, tick: 526}
  task_25: {agent: agent_4, tick: 136}
  task_26: {agent: agent_9, tick: 39}
  task_27: {agent: agent_4, tick: 150}
  task_28: {agent: agent_2, tick: 477}
  task_29: {agent: agent_4, tick: 273}
  task_30: {agent: agent_3, tick: 155}
  task_31: {agent: agent_0, tick: 549}
  task_32: {agent: agent_3, tick: 229}
  task_33: {agent: agent_3, tick: 453}
  task_34: {agent: agent_8, tick: 481}
  task_35: {agent: agent_8, tick: 428}
  task_36: {agent: agent_8, tick: 513}
  task_37: {agent: agent_9, tick: 549}
  task_38: {agent: agent_6, tick: 116}
  task_39: {agent: agent_3, tick: 600}
  task_40: {agent: agent_6, tick: 167}
  task_41: {agent: agent_0, tick: 288}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_9, tick: 213}
  task_44: {agent: agent_3, tick: 561}
  task_45: {agent: agent_6, tick: 51}
  task_46: {agent: agent_1, tick: 578}
  task_47: {agent: agent_9, tick: 147}
  task_48: {agent: agent_6, tick: 441}
  task_49: {agent: agent_4, tick: 93}
  task_50: {agent: agent_3, tick: 204}
  task_51: {agent: agent_3, tick: 45}
  task_52: {agent: agent_3, tick: 26}
  task_53: {agent: agent_9, tick: 401}
  task_54: {agent: agent_7, tick: 456}
  task_55: {agent: agent_8, tick: 397}
  task_56: {agent: agent_5, tick: 332}
  task_57: {agent: agent_6, tick: 263}
  task_58: {agent: agent_5, tick: 58}
  task_59: {agent: agent_6, tick: 232}
  task_60: {agent: agent_0, tick: 412}
  task_61: {agent: agent_0, tick: 152}
  task_62: {agent: agent_0, tick: 46}
  task_63: {agent: agent_7, tick: 166}
  task_64: {agent: agent_3, tick: 110}
  task_65: {agent: agent_4, tick: 377}
  task_66: {agent: agent_0, tick: 324}
  task_67: {agent: agent_7, tick: 579}
  task_68: {agent: agent_7, tick: 243}
  task_69: {agent: agent_4, tick: 216}
  task_70: {agent: agent_6, tick: 66}
  task_71: {agent: agent_6, tick: 573}
  task_72: {agent: agent_7, tick: 495}
  task_73: {agent: agent_3, tick: 518}
  task_74: {agent: agent_5, tick: 176}
  task_75: {agent: agent_5, tick: 121}
  task_76: {agent: agent_3, tick: 296}
  task_77: {agent: agent_5, tick: 521}
  task_78: {agent: agent_2, tick: 577}
  task_79: {agent: agent_3, tick: 388}
  task_80: {agent: agent_4, tick: 465}
  task_81: {agent: agent_4, tick: 403}
  task_82: {agent: agent_2, tick: 203}
  task_83: {agent: agent_4, tick: 172}
  task_84: {agent: agent_2, tick: 269}
  task_85: {agent: agent_0, tick: 511}
  task_86: {agent: agent_4, tick: 580}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_4, tick: 509}
  task_89: {agent: agent_2, tick: 339}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_6, tick: 514}
  task_92: {agent: agent_8, tick: 103}
  task_93: {agent: agent_5, tick: 406}
  task_94: {agent: agent_5, tick: 274}
  task_95: {agent: agent_4, tick: 539}
  task_96: {agent: agent_1, tick: 425}
  task_97: {agent: agent_7, tick: 306}
  task_98: {agent: agent_8, tick: 172}
  task_99: {agent: agent_8, tick: 291}
wall_time_s: 0.142916434
