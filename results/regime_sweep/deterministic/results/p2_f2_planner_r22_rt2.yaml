mission: problem_2
approach: planner
seed: 122022
makespan_ticks: 823
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 186, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 340, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 789}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_2, tick: 505}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_5, tick: 536}
  task_6: {agent: agent_1, tick: 410}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 262}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 604}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_4, tick: 717}
  task_14: {agent: agent_6, tick: 230}
  task_15: {agent: agent_3, tick: 621}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_7, tick: 533}
  task_18: {agent: agent_9, tick: 760}
  task_19: {agent: agent_5, tick: 271}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_4, tick: 821}
  task_22: {agent: agent_9, tick: 695}
  task_23: {agent: agent_1, tick: 749}
  task_24: {agent: agent_9, tick: 261}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_9, tick: 582}
  task_27: {agent: agent_5, tick: 718}
  task_28: {agent: agent_6, tick: 572}
  task_29: {agent: agent_9, tick: 498}
  task_30: {agent: agent_6, tick: 767}
  task_31: {agent: agent_7, tick: 281}
  task_32: {agent: agent_3, tick: 822}
  task_33: {agent: agent_3, tick: 332}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 570}
  task_37: {agent: agent_4, tick: 614}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_3, tick: 408}
  task_40: {agent: agent_6, tick: 505}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_2, tick: 747}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 495}
  task_45: {agent: agent_4, tick: 421}
  task_46: {agent: agent_7, tick: 465}
  task_47: {agent: agent_4, tick: 567}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_3, tick: 785}
  task_50: {agent: agent_5, tick: 696}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_4, tick: 673}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_4, tick: 766}
  task_57: {agent: agent_6, tick: 407}
  task_58: {agent: agent_3, tick: 267}
  task_59: {agent: agent_2, tick: 334}
  task_60: {agent: agent_9, tick: 334}
  task_61: {agent: agent_3, tick: 728}
  task_62: {agent: agent_7, tick: 787}
  task_63: {agent: agent_1, tick: 543}
  task_64: {agent: agent_2, tick: 571}
  task_65: {agent: agent_4, tick: 337}
  task_66: {agent: agent_7, tick: 392}
  task_67: {agent: agent_7, tick: 820}
  task_68: {agent: agent_1, tick: 454}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 335}
  task_72: {agent: agent_1, tick: 335}
  task_73: {agent: agent_6, tick: 464}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_5, tick: 475}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_2, tick: 252}
  task_78: {agent: agent_2, tick: 414}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_4, tick: 292}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_2, tick: 682}
  task_83: {agent: agent_6, tick: 703}
  task_84: {agent: agent_2, tick: 810}
  task_85: {agent: agent_9, tick: 822}
  task_86: {agent: agent_3, tick: 485}
  task_87: {agent: agent_7, tick: 721}
  task_88: {agent: agent_6, tick: 641}
  task_89: {agent: agent_6, tick: 287}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 411}
  task_92: {agent: agent_3, tick: 657}
  task_93: {agent: agent_6, tick: 802}
  task_94: {agent: agent_5, tick: 619}
  task_95: {agent: agent_5, tick: 305}
  task_96: {agent: agent_1, tick: 277}
  task_97: {agent: agent_7, tick: 621}
  task_98: {agent: agent_3, tick: 565}
  task_99: {agent: agent_5, tick: 368}
wall_time_s: 0.355978272
