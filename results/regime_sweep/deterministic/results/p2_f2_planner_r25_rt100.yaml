mission: problem_2
approach: planner
seed: 122025
makespan_ticks: 976
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 173, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 592, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 525}
  task_1: {agent: agent_7, tick: 429}
  task_2: {agent: agent_3, tick: 286}
  task_3: {agent: agent_2, tick: 340}
  task_4: {agent: agent_0, tick: 140}
  task_5: {agent: agent_6, tick: 361}
  task_6: {agent: agent_0, tick: 865}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_0, tick: 473}
  task_9: {agent: agent_1, tick: 570}
  task_10: {agent: agent_7, tick: 308}
  task_11: {agent: agent_3, tick: 501}
  task_12: {agent: agent_9, tick: 736}
  task_13: {agent: agent_9, tick: 130}
  task_14: {agent: agent_2, tick: 304}
  task_15: {agent: agent_5, tick: 423}
  task_16: {agent: agent_8, tick: 393}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_9, tick: 440}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 887}
  task_21: {agent: agent_3, tick: 394}
  task_22: {agent: agent_6, tick: 421}
  task_23: {agent: agent_5, tick: 137}
  task_24: {agent: agent_7, tick: 563}
  task_25: {agent: agent_2, tick: 467}
  task_26: {agent: agent_0, tick: 946}
  task_27: {agent: agent_5, tick: 381}
  task_28: {agent: agent_6, tick: 890}
  task_29: {agent: agent_0, tick: 583}
  task_30: {agent: agent_5, tick: 334}
  task_31: {agent: agent_1, tick: 170}
  task_32: {agent: agent_3, tick: 783}
  task_33: {agent: agent_6, tick: 828}
  task_34: {agent: agent_3, tick: 147}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 73}
  task_37: {agent: agent_0, tick: 974}
  task_38: {agent: agent_2, tick: 913}
  task_39: {agent: agent_6, tick: 78}
  task_40: {agent: agent_6, tick: 769}
  task_41: {agent: agent_7, tick: 864}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 968}
  task_44: {agent: agent_3, tick: 958}
  task_45: {agent: agent_0, tick: 762}
  task_46: {agent: agent_1, tick: 130}
  task_47: {agent: agent_9, tick: 800}
  task_48: {agent: agent_9, tick: 149}
  task_49: {agent: agent_8, tick: 591}
  task_50: {agent: agent_4, tick: 114}
  task_51: {agent: agent_8, tick: 973}
  task_52: {agent: agent_3, tick: 849}
  task_53: {agent: agent_3, tick: 103}
  task_54: {agent: agent_7, tick: 806}
  task_55: {agent: agent_8, tick: 472}
  task_56: {agent: agent_3, tick: 339}
  task_57: {agent: agent_6, tick: 729}
  task_58: {agent: agent_3, tick: 905}
  task_59: {agent: agent_6, tick: 574}
  task_60: {agent: agent_9, tick: 89}
  task_61: {agent: agent_0, tick: 418}
  task_62: {agent: agent_9, tick: 946}
  task_63: {agent: agent_7, tick: 378}
  task_64: {agent: agent_3, tick: 454}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_1, tick: 464}
  task_67: {agent: agent_7, tick: 86}
  task_68: {agent: agent_7, tick: 469}
  task_69: {agent: agent_5, tick: 582}
  task_70: {agent: agent_6, tick: 913}
  task_71: {agent: agent_0, tick: 112}
  task_72: {agent: agent_7, tick: 904}
  task_73: {agent: agent_9, tick: 571}
  task_74: {agent: agent_3, tick: 562}
  task_75: {agent: agent_3, tick: 86}
  task_76: {agent: agent_3, tick: 754}
  task_77: {agent: agent_2, tick: 975}
  task_78: {agent: agent_6, tick: 157}
  task_79: {agent: agent_8, tick: 948}
  task_80: {agent: agent_8, tick: 838}
  task_81: {agent: agent_8, tick: 131}
  task_82: {agent: agent_2, tick: 732}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_2, tick: 798}
  task_85: {agent: agent_9, tick: 374}
  task_86: {agent: agent_8, tick: 895}
  task_87: {agent: agent_7, tick: 751}
  task_88: {agent: agent_6, tick: 970}
  task_89: {agent: agent_2, tick: 868}
  task_90: {agent: agent_2, tick: 537}
  task_91: {agent: agent_4, tick: 69}
  task_92: {agent: agent_0, tick: 348}
  task_93: {agent: agent_2, tick: 409}
  task_94: {agent: agent_6, tick: 475}
  task_95: {agent: agent_8, tick: 103}
  task_96: {agent: agent_1, tick: 384}
  task_97: {agent: agent_9, tick: 464}
  task_98: {agent: agent_5, tick: 491}
  task_99: {agent: agent_8, tick: 326}
wall_time_s: 0.30894837
