mission: problem_2
approach: planner
seed: 123004
makespan_ticks: 894
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 193, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_8, tick: 570, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_4, tick: 711, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 278}
  task_1: {agent: agent_9, tick: 330}
  task_2: {agent: agent_5, tick: 445}
  task_3: {agent: agent_5, tick: 358}
  task_4: {agent: agent_9, tick: 696}
  task_5: {agent: agent_3, tick: 556}
  task_6: {agent: agent_7, tick: 399}
  task_7: {agent: agent_0, tick: 661}
  task_8: {agent: agent_6, tick: 557}
  task_9: {agent: agent_1, tick: 803}
  task_10: {agent: agent_1, tick: 691}
  task_11: {agent: agent_3, tick: 847}
  task_12: {agent: agent_0, tick: 805}
  task_13: {agent: agent_4, tick: 323}
  task_14: {agent: agent_5, tick: 322}
  task_15: {agent: agent_8, tick: 342}
  task_16: {agent: agent_5, tick: 56}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_9, tick: 482}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 91}
  task_21: {agent: agent_4, tick: 297}
  task_22: {agent: agent_3, tick: 681}
  task_23: {agent: agent_7, tick: 823}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_6, tick: 662}
  task_26: {agent: agent_0, tick: 345}
  task_27: {agent: agent_8, tick: 362}
  task_28: {agent: agent_2, tick: 679}
  task_29: {agent: agent_9, tick: 818}
  task_30: {agent: agent_3, tick: 893}
  task_31: {agent: agent_7, tick: 539}
  task_32: {agent: agent_4, tick: 805}
  task_33: {agent: agent_2, tick: 559}
  task_34: {agent: agent_4, tick: 520}
  task_35: {agent: agent_4, tick: 97}
  task_36: {agent: agent_3, tick: 797}
  task_37: {agent: agent_0, tick: 134}
  task_38: {agent: agent_2, tick: 877}
  task_39: {agent: agent_2, tick: 477}
  task_40: {agent: agent_2, tick: 279}
  task_41: {agent: agent_5, tick: 654}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_0, tick: 428}
  task_44: {agent: agent_3, tick: 439}
  task_45: {agent: agent_0, tick: 481}
  task_46: {agent: agent_5, tick: 506}
  task_47: {agent: agent_0, tick: 88}
  task_48: {agent: agent_9, tick: 300}
  task_49: {agent: agent_4, tick: 884}
  task_50: {agent: agent_8, tick: 398}
  task_51: {agent: agent_3, tick: 296}
  task_52: {agent: agent_0, tick: 288}
  task_53: {agent: agent_3, tick: 84}
  task_54: {agent: agent_7, tick: 184}
  task_55: {agent: agent_4, tick: 454}
  task_56: {agent: agent_8, tick: 866}
  task_57: {agent: agent_3, tick: 391}
  task_58: {agent: agent_3, tick: 358}
  task_59: {agent: agent_2, tick: 344}
  task_60: {agent: agent_9, tick: 388}
  task_61: {agent: agent_9, tick: 194}
  task_62: {agent: agent_5, tick: 806}
  task_63: {agent: agent_1, tick: 296}
  task_64: {agent: agent_4, tick: 146}
  task_65: {agent: agent_5, tick: 689}
  task_66: {agent: agent_7, tick: 315}
  task_67: {agent: agent_0, tick: 549}
  task_68: {agent: agent_7, tick: 444}
  task_69: {agent: agent_4, tick: 712}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_6, tick: 361}
  task_72: {agent: agent_1, tick: 102}
  task_73: {agent: agent_0, tick: 193}
  task_74: {agent: agent_3, tick: 140}
  task_75: {agent: agent_3, tick: 67}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 833}
  task_78: {agent: agent_2, tick: 425}
  task_79: {agent: agent_4, tick: 387}
  task_80: {agent: agent_8, tick: 169}
  task_81: {agent: agent_8, tick: 106}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_9, tick: 114}
  task_84: {agent: agent_6, tick: 302}
  task_85: {agent: agent_9, tick: 545}
  task_86: {agent: agent_5, tick: 112}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_5, tick: 865}
  task_89: {agent: agent_6, tick: 145}
  task_90: {agent: agent_6, tick: 846}
  task_91: {agent: agent_6, tick: 437}
  task_92: {agent: agent_6, tick: 707}
  task_93: {agent: agent_6, tick: 467}
  task_94: {agent: agent_3, tick: 180}
  task_95: {agent: agent_8, tick: 538}
  task_96: {agent: agent_0, tick: 851}
  task_97: {agent: agent_7, tick: 506}
  task_98: {agent: agent_8, tick: 492}
  task_99: {agent: agent_5, tick: 171}
wall_time_s: 0.366961897
