mission: problem_2
approach: planner
seed: 122027
makespan_ticks: 872
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 157, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_6, tick: 453, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 814}
  task_1: {agent: agent_7, tick: 655}
  task_2: {agent: agent_5, tick: 871}
  task_3: {agent: agent_2, tick: 416}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_5, tick: 835}
  task_6: {agent: agent_1, tick: 391}
  task_7: {agent: agent_0, tick: 316}
  task_8: {agent: agent_9, tick: 705}
  task_9: {agent: agent_9, tick: 754}
  task_10: {agent: agent_9, tick: 652}
  task_11: {agent: agent_5, tick: 698}
  task_12: {agent: agent_0, tick: 401}
  task_13: {agent: agent_6, tick: 582}
  task_14: {agent: agent_2, tick: 381}
  task_15: {agent: agent_8, tick: 341}
  task_16: {agent: agent_4, tick: 718}
  task_17: {agent: agent_7, tick: 716}
  task_18: {agent: agent_6, tick: 733}
  task_19: {agent: agent_4, tick: 432}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_5, tick: 642}
  task_22: {agent: agent_6, tick: 669}
  task_23: {agent: agent_7, tick: 309}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_6, tick: 342}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 361}
  task_28: {agent: agent_4, tick: 664}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_4, tick: 871}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_4, tick: 817}
  task_33: {agent: agent_3, tick: 719}
  task_34: {agent: agent_5, tick: 780}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_5, tick: 737}
  task_37: {agent: agent_0, tick: 629}
  task_38: {agent: agent_2, tick: 869}
  task_39: {agent: agent_2, tick: 744}
  task_40: {agent: agent_4, tick: 290}
  task_41: {agent: agent_1, tick: 638}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_1, tick: 702}
  task_44: {agent: agent_3, tick: 641}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 704}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_9, tick: 788}
  task_49: {agent: agent_8, tick: 433}
  task_50: {agent: agent_8, tick: 572}
  task_51: {agent: agent_0, tick: 666}
  task_52: {agent: agent_9, tick: 414}
  task_53: {agent: agent_9, tick: 283}
  task_54: {agent: agent_7, tick: 792}
  task_55: {agent: agent_3, tick: 312}
  task_56: {agent: agent_5, tick: 586}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_2, tick: 610}
  task_60: {agent: agent_0, tick: 751}
  task_61: {agent: agent_6, tick: 864}
  task_62: {agent: agent_0, tick: 870}
  task_63: {agent: agent_7, tick: 604}
  task_64: {agent: agent_5, tick: 424}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_7, tick: 412}
  task_67: {agent: agent_0, tick: 833}
  task_68: {agent: agent_1, tick: 797}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_4, tick: 609}
  task_71: {agent: agent_6, tick: 402}
  task_72: {agent: agent_7, tick: 746}
  task_73: {agent: agent_9, tick: 377}
  task_74: {agent: agent_3, tick: 378}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 789}
  task_77: {agent: agent_2, tick: 825}
  task_78: {agent: agent_2, tick: 691}
  task_79: {agent: agent_5, tick: 345}
  task_80: {agent: agent_8, tick: 764}
  task_81: {agent: agent_8, tick: 701}
  task_82: {agent: agent_6, tick: 297}
  task_83: {agent: agent_8, tick: 858}
  task_84: {agent: agent_2, tick: 319}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_5, tick: 292}
  task_87: {agent: agent_1, tick: 329}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_3, tick: 794}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 861}
  task_92: {agent: agent_8, tick: 635}
  task_93: {agent: agent_6, tick: 446}
  task_94: {agent: agent_3, tick: 418}
  task_95: {agent: agent_4, tick: 359}
  task_96: {agent: agent_7, tick: 848}
  task_97: {agent: agent_1, tick: 859}
  task_98: {agent: agent_3, tick: 867}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.349056257
