mission: problem_2
approach: planner
seed: 122017
makespan_ticks: 952
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 258, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 518, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 927}
  task_1: {agent: agent_7, tick: 776}
  task_2: {agent: agent_6, tick: 499}
  task_3: {agent: agent_3, tick: 711}
  task_4: {agent: agent_7, tick: 61}
  task_5: {agent: agent_5, tick: 831}
  task_6: {agent: agent_1, tick: 189}
  task_7: {agent: agent_8, tick: 29}
  task_8: {agent: agent_9, tick: 201}
  task_9: {agent: agent_7, tick: 442}
  task_10: {agent: agent_7, tick: 393}
  task_11: {agent: agent_5, tick: 82}
  task_12: {agent: agent_6, tick: 128}
  task_13: {agent: agent_9, tick: 373}
  task_14: {agent: agent_4, tick: 255}
  task_15: {agent: agent_4, tick: 866}
  task_16: {agent: agent_3, tick: 755}
  task_17: {agent: agent_1, tick: 804}
  task_18: {agent: agent_8, tick: 820}
  task_19: {agent: agent_4, tick: 96}
  task_20: {agent: agent_0, tick: 183}
  task_21: {agent: agent_5, tick: 949}
  task_22: {agent: agent_0, tick: 907}
  task_23: {agent: agent_1, tick: 670}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_4, tick: 762}
  task_26: {agent: agent_0, tick: 743}
  task_27: {agent: agent_3, tick: 243}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_6, tick: 861}
  task_30: {agent: agent_5, tick: 169}
  task_31: {agent: agent_0, tick: 490}
  task_32: {agent: agent_8, tick: 192}
  task_33: {agent: agent_3, tick: 822}
  task_34: {agent: agent_5, tick: 874}
  task_35: {agent: agent_8, tick: 489}
  task_36: {agent: agent_8, tick: 759}
  task_37: {agent: agent_0, tick: 233}
  task_38: {agent: agent_6, tick: 756}
  task_39: {agent: agent_5, tick: 479}
  task_40: {agent: agent_6, tick: 239}
  task_41: {agent: agent_7, tick: 162}
  task_42: {agent: agent_2, tick: 229}
  task_43: {agent: agent_0, tick: 52}
  task_44: {agent: agent_5, tick: 510}
  task_45: {agent: agent_0, tick: 105}
  task_46: {agent: agent_1, tick: 124}
  task_47: {agent: agent_3, tick: 951}
  task_48: {agent: agent_3, tick: 54}
  task_49: {agent: agent_8, tick: 155}
  task_50: {agent: agent_3, tick: 100}
  task_51: {agent: agent_0, tick: 659}
  task_52: {agent: agent_0, tick: 685}
  task_53: {agent: agent_8, tick: 511}
  task_54: {agent: agent_1, tick: 940}
  task_55: {agent: agent_5, tick: 752}
  task_56: {agent: agent_5, tick: 129}
  task_57: {agent: agent_6, tick: 382}
  task_58: {agent: agent_5, tick: 688}
  task_59: {agent: agent_6, tick: 206}
  task_60: {agent: agent_9, tick: 439}
  task_61: {agent: agent_9, tick: 147}
  task_62: {agent: agent_7, tick: 637}
  task_63: {agent: agent_7, tick: 726}
  task_64: {agent: agent_6, tick: 663}
  task_65: {agent: agent_4, tick: 643}
  task_66: {agent: agent_7, tick: 28}
  task_67: {agent: agent_7, tick: 848}
  task_68: {agent: agent_1, tick: 429}
  task_69: {agent: agent_8, tick: 387}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_8, tick: 237}
  task_72: {agent: agent_8, tick: 411}
  task_73: {agent: agent_0, tick: 801}
  task_74: {agent: agent_8, tick: 676}
  task_75: {agent: agent_8, tick: 716}
  task_76: {agent: agent_3, tick: 437}
  task_77: {agent: agent_3, tick: 884}
  task_78: {agent: agent_5, tick: 426}
  task_79: {agent: agent_8, tick: 440}
  task_80: {agent: agent_4, tick: 486}
  task_81: {agent: agent_6, tick: 905}
  task_82: {agent: agent_4, tick: 826}
  task_83: {agent: agent_3, tick: 366}
  task_84: {agent: agent_2, tick: 156}
  task_85: {agent: agent_0, tick: 453}
  task_86: {agent: agent_4, tick: 201}
  task_87: {agent: agent_7, tick: 115}
  task_88: {agent: agent_6, tick: 949}
  task_89: {agent: agent_6, tick: 812}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_8, tick: 926}
  task_92: {agent: agent_3, tick: 224}
  task_93: {agent: agent_3, tick: 145}
  task_94: {agent: agent_6, tick: 459}
  task_95: {agent: agent_4, tick: 411}
  task_96: {agent: agent_1, tick: 897}
  task_97: {agent: agent_1, tick: 703}
  task_98: {agent: agent_4, tick: 702}
  task_99: {agent: agent_4, tick: 168}
wall_time_s: 0.365495931
