mission: problem_2
approach: planner
seed: 123002
makespan_ticks: 1130
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 488, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 810, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 1129}
  task_1: {agent: agent_1, tick: 312}
  task_2: {agent: agent_5, tick: 1117}
  task_3: {agent: agent_5, tick: 411}
  task_4: {agent: agent_7, tick: 747}
  task_5: {agent: agent_2, tick: 972}
  task_6: {agent: agent_7, tick: 727}
  task_7: {agent: agent_0, tick: 1085}
  task_8: {agent: agent_0, tick: 324}
  task_9: {agent: agent_7, tick: 412}
  task_10: {agent: agent_1, tick: 395}
  task_11: {agent: agent_3, tick: 1014}
  task_12: {agent: agent_0, tick: 769}
  task_13: {agent: agent_4, tick: 392}
  task_14: {agent: agent_6, tick: 420}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_8, tick: 338}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_3, tick: 1085}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 387}
  task_21: {agent: agent_5, tick: 1074}
  task_22: {agent: agent_8, tick: 639}
  task_23: {agent: agent_8, tick: 702}
  task_24: {agent: agent_7, tick: 1108}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_2, tick: 637}
  task_29: {agent: agent_0, tick: 1002}
  task_30: {agent: agent_5, tick: 770}
  task_31: {agent: agent_1, tick: 482}
  task_32: {agent: agent_5, tick: 716}
  task_33: {agent: agent_6, tick: 774}
  task_34: {agent: agent_8, tick: 768}
  task_35: {agent: agent_4, tick: 639}
  task_36: {agent: agent_8, tick: 800}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_3, tick: 387}
  task_39: {agent: agent_2, tick: 431}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_7, tick: 791}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 986}
  task_44: {agent: agent_3, tick: 312}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_7, tick: 327}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 411}
  task_49: {agent: agent_4, tick: 993}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_8, tick: 374}
  task_52: {agent: agent_6, tick: 706}
  task_53: {agent: agent_8, tick: 723}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 355}
  task_56: {agent: agent_5, tick: 943}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_6, tick: 666}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_0, tick: 1047}
  task_63: {agent: agent_0, tick: 390}
  task_64: {agent: agent_4, tick: 361}
  task_65: {agent: agent_5, tick: 613}
  task_66: {agent: agent_7, tick: 623}
  task_67: {agent: agent_0, tick: 472}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_5, tick: 441}
  task_70: {agent: agent_2, tick: 726}
  task_71: {agent: agent_0, tick: 664}
  task_72: {agent: agent_7, tick: 653}
  task_73: {agent: agent_6, tick: 1010}
  task_74: {agent: agent_4, tick: 733}
  task_75: {agent: agent_4, tick: 677}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 695}
  task_78: {agent: agent_2, tick: 378}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_3, tick: 658}
  task_81: {agent: agent_3, tick: 678}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_3, tick: 736}
  task_84: {agent: agent_5, tick: 697}
  task_85: {agent: agent_6, tick: 1126}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_2, tick: 1107}
  task_89: {agent: agent_3, tick: 444}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_4, tick: 484}
  task_92: {agent: agent_0, tick: 434}
  task_93: {agent: agent_4, tick: 785}
  task_94: {agent: agent_5, tick: 1003}
  task_95: {agent: agent_3, tick: 485}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_8, tick: 437}
  task_98: {agent: agent_4, tick: 1095}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.387538859
