mission: problem_2
approach: planner
seed: 122027
makespan_ticks: 1042
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 157, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 407, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 701}
  task_1: {agent: agent_1, tick: 656}
  task_2: {agent: agent_2, tick: 1040}
  task_3: {agent: agent_2, tick: 597}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_4, tick: 791}
  task_6: {agent: agent_7, tick: 796}
  task_7: {agent: agent_1, tick: 760}
  task_8: {agent: agent_9, tick: 389}
  task_9: {agent: agent_1, tick: 876}
  task_10: {agent: agent_7, tick: 890}
  task_11: {agent: agent_5, tick: 838}
  task_12: {agent: agent_0, tick: 688}
  task_13: {agent: agent_0, tick: 1039}
  task_14: {agent: agent_4, tick: 403}
  task_15: {agent: agent_4, tick: 1007}
  task_16: {agent: agent_8, tick: 1041}
  task_17: {agent: agent_1, tick: 563}
  task_18: {agent: agent_9, tick: 813}
  task_19: {agent: agent_8, tick: 563}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_5, tick: 743}
  task_22: {agent: agent_9, tick: 749}
  task_23: {agent: agent_7, tick: 1034}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_4, tick: 1040}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 316}
  task_28: {agent: agent_2, tick: 660}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_2, tick: 984}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_8, tick: 331}
  task_33: {agent: agent_2, tick: 781}
  task_34: {agent: agent_4, tick: 702}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_4, tick: 734}
  task_37: {agent: agent_0, tick: 720}
  task_38: {agent: agent_6, tick: 336}
  task_39: {agent: agent_5, tick: 1037}
  task_40: {agent: agent_2, tick: 816}
  task_41: {agent: agent_0, tick: 554}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 408}
  task_44: {agent: agent_5, tick: 997}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 668}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_0, tick: 1009}
  task_49: {agent: agent_8, tick: 817}
  task_50: {agent: agent_8, tick: 851}
  task_51: {agent: agent_4, tick: 284}
  task_52: {agent: agent_9, tick: 649}
  task_53: {agent: agent_9, tick: 840}
  task_54: {agent: agent_7, tick: 343}
  task_55: {agent: agent_8, tick: 958}
  task_56: {agent: agent_5, tick: 787}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_5, tick: 947}
  task_60: {agent: agent_9, tick: 608}
  task_61: {agent: agent_0, tick: 920}
  task_62: {agent: agent_1, tick: 1014}
  task_63: {agent: agent_1, tick: 950}
  task_64: {agent: agent_2, tick: 939}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_1, tick: 729}
  task_67: {agent: agent_0, tick: 343}
  task_68: {agent: agent_9, tick: 902}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 364}
  task_71: {agent: agent_9, tick: 1030}
  task_72: {agent: agent_7, tick: 722}
  task_73: {agent: agent_0, tick: 778}
  task_74: {agent: agent_4, tick: 853}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 350}
  task_77: {agent: agent_2, tick: 717}
  task_78: {agent: agent_4, tick: 606}
  task_79: {agent: agent_8, tick: 991}
  task_80: {agent: agent_8, tick: 651}
  task_81: {agent: agent_0, tick: 588}
  task_82: {agent: agent_5, tick: 389}
  task_83: {agent: agent_0, tick: 962}
  task_84: {agent: agent_4, tick: 959}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_5, tick: 605}
  task_87: {agent: agent_1, tick: 615}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_2, tick: 550}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 971}
  task_92: {agent: agent_0, tick: 400}
  task_93: {agent: agent_2, tick: 323}
  task_94: {agent: agent_2, tick: 894}
  task_95: {agent: agent_5, tick: 565}
  task_96: {agent: agent_7, tick: 585}
  task_97: {agent: agent_1, tick: 319}
  task_98: {agent: agent_5, tick: 332}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.312040198
