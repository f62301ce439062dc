mission: problem_2
approach: planner
seed: 122027
makespan_ticks: 692
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 157, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_6, tick: 363, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 634}
  task_1: {agent: agent_7, tick: 475}
  task_2: {agent: agent_5, tick: 691}
  task_3: {agent: agent_2, tick: 326}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_5, tick: 655}
  task_6: {agent: agent_1, tick: 301}
  task_7: {agent: agent_0, tick: 226}
  task_8: {agent: agent_9, tick: 525}
  task_9: {agent: agent_9, tick: 574}
  task_10: {agent: agent_9, tick: 472}
  task_11: {agent: agent_5, tick: 518}
  task_12: {agent: agent_0, tick: 311}
  task_13: {agent: agent_6, tick: 402}
  task_14: {agent: agent_2, tick: 291}
  task_15: {agent: agent_8, tick: 251}
  task_16: {agent: agent_4, tick: 538}
  task_17: {agent: agent_7, tick: 536}
  task_18: {agent: agent_6, tick: 553}
  task_19: {agent: agent_4, tick: 342}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_5, tick: 462}
  task_22: {agent: agent_6, tick: 489}
  task_23: {agent: agent_7, tick: 219}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_6, tick: 252}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 271}
  task_28: {agent: agent_4, tick: 484}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_4, tick: 691}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_4, tick: 637}
  task_33: {agent: agent_3, tick: 539}
  task_34: {agent: agent_5, tick: 600}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_5, tick: 557}
  task_37: {agent: agent_0, tick: 449}
  task_38: {agent: agent_2, tick: 689}
  task_39: {agent: agent_2, tick: 564}
  task_40: {agent: agent_4, tick: 200}
  task_41: {agent: agent_1, tick: 458}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_1, tick: 522}
  task_44: {agent: agent_3, tick: 461}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 524}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_9, tick: 608}
  task_49: {agent: agent_8, tick: 343}
  task_50: {agent: agent_8, tick: 392}
  task_51: {agent: agent_0, tick: 486}
  task_52: {agent: agent_9, tick: 324}
  task_53: {agent: agent_9, tick: 193}
  task_54: {agent: agent_7, tick: 612}
  task_55: {agent: agent_3, tick: 222}
  task_56: {agent: agent_5, tick: 406}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_2, tick: 430}
  task_60: {agent: agent_0, tick: 571}
  task_61: {agent: agent_6, tick: 684}
  task_62: {agent: agent_0, tick: 690}
  task_63: {agent: agent_7, tick: 424}
  task_64: {agent: agent_5, tick: 334}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_7, tick: 322}
  task_67: {agent: agent_0, tick: 653}
  task_68: {agent: agent_1, tick: 617}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_4, tick: 429}
  task_71: {agent: agent_6, tick: 312}
  task_72: {agent: agent_7, tick: 566}
  task_73: {agent: agent_9, tick: 287}
  task_74: {agent: agent_3, tick: 288}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 609}
  task_77: {agent: agent_2, tick: 645}
  task_78: {agent: agent_2, tick: 511}
  task_79: {agent: agent_5, tick: 255}
  task_80: {agent: agent_8, tick: 584}
  task_81: {agent: agent_8, tick: 521}
  task_82: {agent: agent_6, tick: 207}
  task_83: {agent: agent_8, tick: 678}
  task_84: {agent: agent_2, tick: 229}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_5, tick: 202}
  task_87: {agent: agent_1, tick: 239}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_3, tick: 614}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 681}
  task_92: {agent: agent_8, tick: 455}
  task_93: {agent: agent_6, tick: 356}
  task_94: {agent: agent_3, tick: 328}
  task_95: {agent: agent_4, tick: 269}
  task_96: {agent: agent_7, tick: 668}
  task_97: {agent: agent_1, tick: 679}
  task_98: {agent: agent_3, tick: 687}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.30801784
