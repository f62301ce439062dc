mission: problem_2
approach: planner
seed: 122021
makespan_ticks: 898
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 160, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 621, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_1, tick: 610}
  task_2: {agent: agent_4, tick: 562}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_9, tick: 790}
  task_5: {agent: agent_2, tick: 568}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_0, tick: 253}
  task_10: {agent: agent_1, tick: 731}
  task_11: {agent: agent_4, tick: 529}
  task_12: {agent: agent_4, tick: 890}
  task_13: {agent: agent_9, tick: 367}
  task_14: {agent: agent_6, tick: 340}
  task_15: {agent: agent_4, tick: 302}
  task_16: {agent: agent_8, tick: 787}
  task_17: {agent: agent_9, tick: 485}
  task_18: {agent: agent_0, tick: 608}
  task_19: {agent: agent_5, tick: 743}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_8, tick: 396}
  task_22: {agent: agent_8, tick: 501}
  task_23: {agent: agent_1, tick: 445}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_2, tick: 825}
  task_29: {agent: agent_6, tick: 401}
  task_30: {agent: agent_2, tick: 435}
  task_31: {agent: agent_8, tick: 428}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_2, tick: 713}
  task_34: {agent: agent_4, tick: 698}
  task_35: {agent: agent_5, tick: 467}
  task_36: {agent: agent_4, tick: 605}
  task_37: {agent: agent_6, tick: 794}
  task_38: {agent: agent_2, tick: 866}
  task_39: {agent: agent_6, tick: 560}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_9, tick: 228}
  task_42: {agent: agent_2, tick: 305}
  task_43: {agent: agent_7, tick: 331}
  task_44: {agent: agent_4, tick: 842}
  task_45: {agent: agent_8, tick: 895}
  task_46: {agent: agent_7, tick: 228}
  task_47: {agent: agent_6, tick: 868}
  task_48: {agent: agent_8, tick: 333}
  task_49: {agent: agent_4, tick: 383}
  task_50: {agent: agent_8, tick: 685}
  task_51: {agent: agent_0, tick: 441}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_8, tick: 527}
  task_54: {agent: agent_7, tick: 378}
  task_55: {agent: agent_5, tick: 436}
  task_56: {agent: agent_4, tick: 478}
  task_57: {agent: agent_6, tick: 762}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_5, tick: 897}
  task_60: {agent: agent_6, tick: 277}
  task_61: {agent: agent_9, tick: 886}
  task_62: {agent: agent_1, tick: 293}
  task_63: {agent: agent_7, tick: 883}
  task_64: {agent: agent_5, tick: 563}
  task_65: {agent: agent_5, tick: 258}
  task_66: {agent: agent_1, tick: 548}
  task_67: {agent: agent_7, tick: 808}
  task_68: {agent: agent_0, tick: 329}
  task_69: {agent: agent_8, tick: 281}
  task_70: {agent: agent_2, tick: 894}
  task_71: {agent: agent_9, tick: 312}
  task_72: {agent: agent_7, tick: 744}
  task_73: {agent: agent_4, tick: 799}
  task_74: {agent: agent_5, tick: 519}
  task_75: {agent: agent_8, tick: 563}
  task_76: {agent: agent_8, tick: 248}
  task_77: {agent: agent_2, tick: 775}
  task_78: {agent: agent_6, tick: 717}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 731}
  task_82: {agent: agent_2, tick: 240}
  task_83: {agent: agent_9, tick: 428}
  task_84: {agent: agent_2, tick: 369}
  task_85: {agent: agent_0, tick: 543}
  task_86: {agent: agent_8, tick: 843}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_6, tick: 464}
  task_89: {agent: agent_5, tick: 801}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 398}
  task_92: {agent: agent_4, tick: 272}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 506}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_9, tick: 578}
  task_97: {agent: agent_7, tick: 474}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_5, tick: 330}
wall_time_s: 0.325668919
