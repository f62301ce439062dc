mission: problem_2
approach: planner
seed: 122027
makespan_ticks: 845
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 157, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 309, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 465}
  task_1: {agent: agent_1, tick: 460}
  task_2: {agent: agent_2, tick: 811}
  task_3: {agent: agent_2, tick: 368}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_4, tick: 595}
  task_6: {agent: agent_7, tick: 600}
  task_7: {agent: agent_1, tick: 564}
  task_8: {agent: agent_9, tick: 291}
  task_9: {agent: agent_1, tick: 680}
  task_10: {agent: agent_7, tick: 694}
  task_11: {agent: agent_5, tick: 642}
  task_12: {agent: agent_0, tick: 492}
  task_13: {agent: agent_0, tick: 843}
  task_14: {agent: agent_4, tick: 305}
  task_15: {agent: agent_4, tick: 811}
  task_16: {agent: agent_8, tick: 805}
  task_17: {agent: agent_1, tick: 367}
  task_18: {agent: agent_9, tick: 617}
  task_19: {agent: agent_8, tick: 327}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_5, tick: 547}
  task_22: {agent: agent_9, tick: 553}
  task_23: {agent: agent_7, tick: 838}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_4, tick: 844}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 218}
  task_28: {agent: agent_2, tick: 431}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_2, tick: 755}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_8, tick: 233}
  task_33: {agent: agent_2, tick: 552}
  task_34: {agent: agent_4, tick: 506}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_4, tick: 538}
  task_37: {agent: agent_0, tick: 524}
  task_38: {agent: agent_6, tick: 238}
  task_39: {agent: agent_5, tick: 841}
  task_40: {agent: agent_2, tick: 587}
  task_41: {agent: agent_0, tick: 358}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 310}
  task_44: {agent: agent_5, tick: 801}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 472}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_0, tick: 813}
  task_49: {agent: agent_8, tick: 580}
  task_50: {agent: agent_8, tick: 615}
  task_51: {agent: agent_4, tick: 186}
  task_52: {agent: agent_9, tick: 453}
  task_53: {agent: agent_9, tick: 644}
  task_54: {agent: agent_7, tick: 245}
  task_55: {agent: agent_8, tick: 721}
  task_56: {agent: agent_5, tick: 591}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_5, tick: 751}
  task_60: {agent: agent_9, tick: 412}
  task_61: {agent: agent_0, tick: 724}
  task_62: {agent: agent_1, tick: 818}
  task_63: {agent: agent_1, tick: 754}
  task_64: {agent: agent_2, tick: 710}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_1, tick: 533}
  task_67: {agent: agent_0, tick: 245}
  task_68: {agent: agent_9, tick: 706}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 266}
  task_71: {agent: agent_9, tick: 834}
  task_72: {agent: agent_7, tick: 526}
  task_73: {agent: agent_0, tick: 582}
  task_74: {agent: agent_4, tick: 657}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 252}
  task_77: {agent: agent_2, tick: 488}
  task_78: {agent: agent_4, tick: 410}
  task_79: {agent: agent_8, tick: 754}
  task_80: {agent: agent_8, tick: 414}
  task_81: {agent: agent_0, tick: 392}
  task_82: {agent: agent_5, tick: 291}
  task_83: {agent: agent_0, tick: 766}
  task_84: {agent: agent_4, tick: 763}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_5, tick: 409}
  task_87: {agent: agent_1, tick: 419}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_2, tick: 322}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 775}
  task_92: {agent: agent_0, tick: 302}
  task_93: {agent: agent_2, tick: 225}
  task_94: {agent: agent_2, tick: 665}
  task_95: {agent: agent_5, tick: 369}
  task_96: {agent: agent_7, tick: 389}
  task_97: {agent: agent_1, tick: 221}
  task_98: {agent: agent_5, tick: 234}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.399504046
