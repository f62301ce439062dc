mission: problem_2
approach: planner
seed: 122027
makespan_ticks: 962
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 157, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 367, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 621}
  task_1: {agent: agent_1, tick: 576}
  task_2: {agent: agent_2, tick: 960}
  task_3: {agent: agent_2, tick: 517}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_4, tick: 711}
  task_6: {agent: agent_7, tick: 716}
  task_7: {agent: agent_1, tick: 680}
  task_8: {agent: agent_9, tick: 349}
  task_9: {agent: agent_1, tick: 796}
  task_10: {agent: agent_7, tick: 810}
  task_11: {agent: agent_5, tick: 758}
  task_12: {agent: agent_0, tick: 608}
  task_13: {agent: agent_0, tick: 959}
  task_14: {agent: agent_4, tick: 363}
  task_15: {agent: agent_4, tick: 927}
  task_16: {agent: agent_8, tick: 961}
  task_17: {agent: agent_1, tick: 483}
  task_18: {agent: agent_9, tick: 733}
  task_19: {agent: agent_8, tick: 483}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_5, tick: 663}
  task_22: {agent: agent_9, tick: 669}
  task_23: {agent: agent_7, tick: 954}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_4, tick: 960}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 276}
  task_28: {agent: agent_2, tick: 580}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_2, tick: 904}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_8, tick: 291}
  task_33: {agent: agent_2, tick: 701}
  task_34: {agent: agent_4, tick: 622}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_4, tick: 654}
  task_37: {agent: agent_0, tick: 640}
  task_38: {agent: agent_6, tick: 296}
  task_39: {agent: agent_5, tick: 957}
  task_40: {agent: agent_2, tick: 736}
  task_41: {agent: agent_0, tick: 474}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 368}
  task_44: {agent: agent_5, tick: 917}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 588}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_0, tick: 929}
  task_49: {agent: agent_8, tick: 737}
  task_50: {agent: agent_8, tick: 771}
  task_51: {agent: agent_4, tick: 244}
  task_52: {agent: agent_9, tick: 569}
  task_53: {agent: agent_9, tick: 760}
  task_54: {agent: agent_7, tick: 303}
  task_55: {agent: agent_8, tick: 878}
  task_56: {agent: agent_5, tick: 707}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_5, tick: 867}
  task_60: {agent: agent_9, tick: 528}
  task_61: {agent: agent_0, tick: 840}
  task_62: {agent: agent_1, tick: 934}
  task_63: {agent: agent_1, tick: 870}
  task_64: {agent: agent_2, tick: 859}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_1, tick: 649}
  task_67: {agent: agent_0, tick: 303}
  task_68: {agent: agent_9, tick: 822}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 324}
  task_71: {agent: agent_9, tick: 950}
  task_72: {agent: agent_7, tick: 642}
  task_73: {agent: agent_0, tick: 698}
  task_74: {agent: agent_4, tick: 773}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 310}
  task_77: {agent: agent_2, tick: 637}
  task_78: {agent: agent_4, tick: 526}
  task_79: {agent: agent_8, tick: 911}
  task_80: {agent: agent_8, tick: 571}
  task_81: {agent: agent_0, tick: 508}
  task_82: {agent: agent_5, tick: 349}
  task_83: {agent: agent_0, tick: 882}
  task_84: {agent: agent_4, tick: 879}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_5, tick: 525}
  task_87: {agent: agent_1, tick: 535}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_2, tick: 470}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 891}
  task_92: {agent: agent_0, tick: 360}
  task_93: {agent: agent_2, tick: 283}
  task_94: {agent: agent_2, tick: 814}
  task_95: {agent: agent_5, tick: 485}
  task_96: {agent: agent_7, tick: 505}
  task_97: {agent: agent_1, tick: 279}
  task_98: {agent: agent_5, tick: 292}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.30779385
