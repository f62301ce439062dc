mission: problem_2
approach: planner
seed: 123001
makespan_ticks: 855
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 239, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 410, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 590, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 143}
  task_1: {agent: agent_1, tick: 452}
  task_2: {agent: agent_6, tick: 536}
  task_3: {agent: agent_3, tick: 38}
  task_4: {agent: agent_7, tick: 627}
  task_5: {agent: agent_5, tick: 751}
  task_6: {agent: agent_7, tick: 688}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_0, tick: 143}
  task_9: {agent: agent_7, tick: 225}
  task_10: {agent: agent_1, tick: 536}
  task_11: {agent: agent_5, tick: 684}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_8, tick: 669}
  task_14: {agent: agent_6, tick: 838}
  task_15: {agent: agent_8, tick: 322}
  task_16: {agent: agent_4, tick: 162}
  task_17: {agent: agent_1, tick: 295}
  task_18: {agent: agent_8, tick: 756}
  task_19: {agent: agent_8, tick: 131}
  task_20: {agent: agent_6, tick: 139}
  task_21: {agent: agent_3, tick: 787}
  task_22: {agent: agent_4, tick: 793}
  task_23: {agent: agent_1, tick: 707}
  task_24: {agent: agent_9, tick: 135}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_6, tick: 747}
  task_27: {agent: agent_8, tick: 377}
  task_28: {agent: agent_6, tick: 227}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_6, tick: 610}
  task_31: {agent: agent_9, tick: 202}
  task_32: {agent: agent_8, tick: 392}
  task_33: {agent: agent_4, tick: 108}
  task_34: {agent: agent_5, tick: 794}
  task_35: {agent: agent_8, tick: 854}
  task_36: {agent: agent_5, tick: 634}
  task_37: {agent: agent_6, tick: 706}
  task_38: {agent: agent_6, tick: 175}
  task_39: {agent: agent_6, tick: 354}
  task_40: {agent: agent_6, tick: 790}
  task_41: {agent: agent_0, tick: 296}
  task_42: {agent: agent_3, tick: 518}
  task_43: {agent: agent_1, tick: 371}
  task_44: {agent: agent_5, tick: 191}
  task_45: {agent: agent_0, tick: 463}
  task_46: {agent: agent_7, tick: 498}
  task_47: {agent: agent_0, tick: 542}
  task_48: {agent: agent_8, tick: 556}
  task_49: {agent: agent_5, tick: 490}
  task_50: {agent: agent_8, tick: 452}
  task_51: {agent: agent_9, tick: 272}
  task_52: {agent: agent_9, tick: 299}
  task_53: {agent: agent_9, tick: 167}
  task_54: {agent: agent_7, tick: 573}
  task_55: {agent: agent_5, tick: 122}
  task_56: {agent: agent_8, tick: 639}
  task_57: {agent: agent_6, tick: 459}
  task_58: {agent: agent_5, tick: 58}
  task_59: {agent: agent_4, tick: 582}
  task_60: {agent: agent_3, tick: 664}
  task_61: {agent: agent_0, tick: 195}
  task_62: {agent: agent_7, tick: 118}
  task_63: {agent: agent_1, tick: 166}
  task_64: {agent: agent_3, tick: 721}
  task_65: {agent: agent_4, tick: 342}
  task_66: {agent: agent_7, tick: 73}
  task_67: {agent: agent_7, tick: 757}
  task_68: {agent: agent_7, tick: 331}
  task_69: {agent: agent_8, tick: 169}
  task_70: {agent: agent_5, tick: 296}
  task_71: {agent: agent_3, tick: 582}
  task_72: {agent: agent_0, tick: 336}
  task_73: {agent: agent_9, tick: 369}
  task_74: {agent: agent_5, tick: 853}
  task_75: {agent: agent_8, tick: 830}
  task_76: {agent: agent_8, tick: 229}
  task_77: {agent: agent_6, tick: 293}
  task_78: {agent: agent_4, tick: 680}
  task_79: {agent: agent_4, tick: 42}
  task_80: {agent: agent_3, tick: 393}
  task_81: {agent: agent_3, tick: 174}
  task_82: {agent: agent_4, tick: 455}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_5, tick: 395}
  task_85: {agent: agent_4, tick: 854}
  task_86: {agent: agent_3, tick: 275}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_3, tick: 326}
  task_89: {agent: agent_4, tick: 222}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_8, tick: 536}
  task_92: {agent: agent_8, tick: 359}
  task_93: {agent: agent_2, tick: 161}
  task_94: {agent: agent_3, tick: 850}
  task_95: {agent: agent_3, tick: 94}
  task_96: {agent: agent_5, tick: 231}
  task_97: {agent: agent_8, tick: 781}
  task_98: {agent: agent_8, tick: 55}
  task_99: {agent: agent_4, tick: 298}
wall_time_s: 0.36487404
