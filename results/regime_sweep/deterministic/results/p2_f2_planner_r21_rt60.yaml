mission: problem_2
approach: planner
seed: 122021
makespan_ticks: 938
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 160, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 641, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_1, tick: 630}
  task_2: {agent: agent_4, tick: 582}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_9, tick: 830}
  task_5: {agent: agent_2, tick: 588}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_0, tick: 273}
  task_10: {agent: agent_1, tick: 771}
  task_11: {agent: agent_4, tick: 549}
  task_12: {agent: agent_4, tick: 930}
  task_13: {agent: agent_9, tick: 387}
  task_14: {agent: agent_6, tick: 360}
  task_15: {agent: agent_4, tick: 322}
  task_16: {agent: agent_8, tick: 827}
  task_17: {agent: agent_9, tick: 505}
  task_18: {agent: agent_0, tick: 628}
  task_19: {agent: agent_5, tick: 783}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_8, tick: 416}
  task_22: {agent: agent_8, tick: 521}
  task_23: {agent: agent_1, tick: 465}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_2, tick: 865}
  task_29: {agent: agent_6, tick: 421}
  task_30: {agent: agent_2, tick: 455}
  task_31: {agent: agent_8, tick: 448}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_2, tick: 753}
  task_34: {agent: agent_4, tick: 738}
  task_35: {agent: agent_5, tick: 487}
  task_36: {agent: agent_4, tick: 625}
  task_37: {agent: agent_6, tick: 834}
  task_38: {agent: agent_2, tick: 906}
  task_39: {agent: agent_6, tick: 580}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_9, tick: 248}
  task_42: {agent: agent_2, tick: 325}
  task_43: {agent: agent_7, tick: 351}
  task_44: {agent: agent_4, tick: 882}
  task_45: {agent: agent_8, tick: 935}
  task_46: {agent: agent_7, tick: 248}
  task_47: {agent: agent_6, tick: 908}
  task_48: {agent: agent_8, tick: 353}
  task_49: {agent: agent_4, tick: 403}
  task_50: {agent: agent_8, tick: 725}
  task_51: {agent: agent_0, tick: 461}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_8, tick: 547}
  task_54: {agent: agent_7, tick: 398}
  task_55: {agent: agent_5, tick: 456}
  task_56: {agent: agent_4, tick: 498}
  task_57: {agent: agent_6, tick: 802}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_5, tick: 937}
  task_60: {agent: agent_6, tick: 297}
  task_61: {agent: agent_9, tick: 926}
  task_62: {agent: agent_1, tick: 313}
  task_63: {agent: agent_7, tick: 923}
  task_64: {agent: agent_5, tick: 583}
  task_65: {agent: agent_5, tick: 278}
  task_66: {agent: agent_1, tick: 568}
  task_67: {agent: agent_7, tick: 848}
  task_68: {agent: agent_0, tick: 349}
  task_69: {agent: agent_8, tick: 301}
  task_70: {agent: agent_2, tick: 934}
  task_71: {agent: agent_9, tick: 332}
  task_72: {agent: agent_7, tick: 784}
  task_73: {agent: agent_4, tick: 839}
  task_74: {agent: agent_5, tick: 539}
  task_75: {agent: agent_8, tick: 583}
  task_76: {agent: agent_8, tick: 268}
  task_77: {agent: agent_2, tick: 815}
  task_78: {agent: agent_6, tick: 757}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 771}
  task_82: {agent: agent_2, tick: 260}
  task_83: {agent: agent_9, tick: 448}
  task_84: {agent: agent_2, tick: 389}
  task_85: {agent: agent_0, tick: 563}
  task_86: {agent: agent_8, tick: 883}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_6, tick: 484}
  task_89: {agent: agent_5, tick: 841}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 418}
  task_92: {agent: agent_4, tick: 292}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 526}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_9, tick: 598}
  task_97: {agent: agent_7, tick: 494}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_5, tick: 350}
wall_time_s: 0.343242503
