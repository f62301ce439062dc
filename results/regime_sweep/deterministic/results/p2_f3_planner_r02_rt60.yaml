mission: problem_2
approach: planner
seed: 123002
makespan_ticks: 1010
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 448, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 730, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 1009}
  task_1: {agent: agent_1, tick: 272}
  task_2: {agent: agent_5, tick: 997}
  task_3: {agent: agent_5, tick: 371}
  task_4: {agent: agent_7, tick: 667}
  task_5: {agent: agent_2, tick: 852}
  task_6: {agent: agent_7, tick: 647}
  task_7: {agent: agent_0, tick: 965}
  task_8: {agent: agent_0, tick: 284}
  task_9: {agent: agent_7, tick: 372}
  task_10: {agent: agent_1, tick: 355}
  task_11: {agent: agent_3, tick: 894}
  task_12: {agent: agent_0, tick: 689}
  task_13: {agent: agent_4, tick: 352}
  task_14: {agent: agent_6, tick: 380}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_8, tick: 298}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_3, tick: 965}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 347}
  task_21: {agent: agent_5, tick: 954}
  task_22: {agent: agent_8, tick: 559}
  task_23: {agent: agent_8, tick: 622}
  task_24: {agent: agent_7, tick: 988}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_2, tick: 557}
  task_29: {agent: agent_0, tick: 882}
  task_30: {agent: agent_5, tick: 690}
  task_31: {agent: agent_1, tick: 442}
  task_32: {agent: agent_5, tick: 636}
  task_33: {agent: agent_6, tick: 694}
  task_34: {agent: agent_8, tick: 688}
  task_35: {agent: agent_4, tick: 559}
  task_36: {agent: agent_8, tick: 720}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_3, tick: 347}
  task_39: {agent: agent_2, tick: 391}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_7, tick: 711}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 866}
  task_44: {agent: agent_3, tick: 272}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_7, tick: 287}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 371}
  task_49: {agent: agent_4, tick: 873}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_8, tick: 334}
  task_52: {agent: agent_6, tick: 626}
  task_53: {agent: agent_8, tick: 643}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 315}
  task_56: {agent: agent_5, tick: 823}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_6, tick: 586}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_0, tick: 927}
  task_63: {agent: agent_0, tick: 350}
  task_64: {agent: agent_4, tick: 321}
  task_65: {agent: agent_5, tick: 533}
  task_66: {agent: agent_7, tick: 543}
  task_67: {agent: agent_0, tick: 432}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_5, tick: 401}
  task_70: {agent: agent_2, tick: 646}
  task_71: {agent: agent_0, tick: 584}
  task_72: {agent: agent_7, tick: 573}
  task_73: {agent: agent_6, tick: 890}
  task_74: {agent: agent_4, tick: 653}
  task_75: {agent: agent_4, tick: 597}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 615}
  task_78: {agent: agent_2, tick: 338}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_3, tick: 578}
  task_81: {agent: agent_3, tick: 598}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_3, tick: 656}
  task_84: {agent: agent_5, tick: 617}
  task_85: {agent: agent_6, tick: 1006}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_2, tick: 987}
  task_89: {agent: agent_3, tick: 404}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_4, tick: 444}
  task_92: {agent: agent_0, tick: 394}
  task_93: {agent: agent_4, tick: 705}
  task_94: {agent: agent_5, tick: 883}
  task_95: {agent: agent_3, tick: 445}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_8, tick: 397}
  task_98: {agent: agent_4, tick: 975}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.445259522
