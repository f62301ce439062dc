mission: problem_2
approach: planner
seed: 123004
makespan_ticks: 831
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 193, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 546, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 695, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 511}
  task_1: {agent: agent_7, tick: 545}
  task_2: {agent: agent_6, tick: 318}
  task_3: {agent: agent_6, tick: 478}
  task_4: {agent: agent_1, tick: 387}
  task_5: {agent: agent_3, tick: 247}
  task_6: {agent: agent_7, tick: 284}
  task_7: {agent: agent_7, tick: 626}
  task_8: {agent: agent_9, tick: 251}
  task_9: {agent: agent_7, tick: 494}
  task_10: {agent: agent_9, tick: 291}
  task_11: {agent: agent_4, tick: 299}
  task_12: {agent: agent_0, tick: 609}
  task_13: {agent: agent_9, tick: 595}
  task_14: {agent: agent_6, tick: 512}
  task_15: {agent: agent_3, tick: 774}
  task_16: {agent: agent_5, tick: 56}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_0, tick: 757}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 91}
  task_21: {agent: agent_4, tick: 242}
  task_22: {agent: agent_0, tick: 417}
  task_23: {agent: agent_7, tick: 384}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_4, tick: 460}
  task_26: {agent: agent_0, tick: 239}
  task_27: {agent: agent_3, tick: 794}
  task_28: {agent: agent_3, tick: 425}
  task_29: {agent: agent_8, tick: 423}
  task_30: {agent: agent_4, tick: 385}
  task_31: {agent: agent_0, tick: 788}
  task_32: {agent: agent_3, tick: 726}
  task_33: {agent: agent_6, tick: 602}
  task_34: {agent: agent_4, tick: 804}
  task_35: {agent: agent_4, tick: 97}
  task_36: {agent: agent_4, tick: 761}
  task_37: {agent: agent_0, tick: 134}
  task_38: {agent: agent_2, tick: 472}
  task_39: {agent: agent_2, tick: 684}
  task_40: {agent: agent_6, tick: 432}
  task_41: {agent: agent_1, tick: 643}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 684}
  task_44: {agent: agent_3, tick: 535}
  task_45: {agent: agent_6, tick: 689}
  task_46: {agent: agent_1, tick: 472}
  task_47: {agent: agent_0, tick: 88}
  task_48: {agent: agent_4, tick: 398}
  task_49: {agent: agent_4, tick: 630}
  task_50: {agent: agent_4, tick: 664}
  task_51: {agent: agent_9, tick: 508}
  task_52: {agent: agent_6, tick: 397}
  task_53: {agent: agent_3, tick: 84}
  task_54: {agent: agent_7, tick: 184}
  task_55: {agent: agent_3, tick: 325}
  task_56: {agent: agent_4, tick: 345}
  task_57: {agent: agent_6, tick: 830}
  task_58: {agent: agent_8, tick: 317}
  task_59: {agent: agent_6, tick: 799}
  task_60: {agent: agent_0, tick: 325}
  task_61: {agent: agent_9, tick: 194}
  task_62: {agent: agent_1, tick: 306}
  task_63: {agent: agent_1, tick: 241}
  task_64: {agent: agent_4, tick: 146}
  task_65: {agent: agent_2, tick: 356}
  task_66: {agent: agent_1, tick: 768}
  task_67: {agent: agent_1, tick: 339}
  task_68: {agent: agent_1, tick: 443}
  task_69: {agent: agent_8, tick: 367}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 454}
  task_72: {agent: agent_1, tick: 102}
  task_73: {agent: agent_0, tick: 193}
  task_74: {agent: agent_3, tick: 140}
  task_75: {agent: agent_3, tick: 67}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 483}
  task_78: {agent: agent_2, tick: 631}
  task_79: {agent: agent_3, tick: 358}
  task_80: {agent: agent_8, tick: 169}
  task_81: {agent: agent_8, tick: 106}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_9, tick: 114}
  task_84: {agent: agent_2, tick: 296}
  task_85: {agent: agent_0, tick: 478}
  task_86: {agent: agent_5, tick: 112}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_2, tick: 405}
  task_89: {agent: agent_6, tick: 145}
  task_90: {agent: agent_4, tick: 530}
  task_91: {agent: agent_9, tick: 394}
  task_92: {agent: agent_9, tick: 690}
  task_93: {agent: agent_6, tick: 256}
  task_94: {agent: agent_3, tick: 180}
  task_95: {agent: agent_8, tick: 462}
  task_96: {agent: agent_7, tick: 785}
  task_97: {agent: agent_1, tick: 527}
  task_98: {agent: agent_3, tick: 675}
  task_99: {agent: agent_5, tick: 171}
wall_time_s: 0.514223656
