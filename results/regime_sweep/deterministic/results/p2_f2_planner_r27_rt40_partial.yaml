mission: problem_2
approach: planner
seed: 122027
makespan_ticks: 752
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 157, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_6, tick: 393, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 694}
  task_1: {agent: agent_7, tick: 535}
  task_2: {agent: agent_5, tick: 751}
  task_3: {agent: agent_2, tick: 356}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_5, tick: 715}
  task_6: {agent: agent_1, tick: 331}
  task_7: {agent: agent_0, tick: 256}
  task_8: {agent: agent_9, tick: 585}
  task_9: {agent: agent_9, tick: 634}
  task_10: {agent: agent_9, tick: 532}
  task_11: {agent: agent_5, tick: 578}
  task_12: {agent: agent_0, tick: 341}
  task_13: {agent: agent_6, tick: 462}
  task_14: {agent: agent_2, tick: 321}
  task_15: {agent: agent_8, tick: 281}
  task_16: {agent: agent_4, tick: 598}
  task_17: {agent: agent_7, tick: 596}
  task_18: {agent: agent_6, tick: 613}
  task_19: {agent: agent_4, tick: 372}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_5, tick: 522}
  task_22: {agent: agent_6, tick: 549}
  task_23: {agent: agent_7, tick: 249}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_6, tick: 282}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 301}
  task_28: {agent: agent_4, tick: 544}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_4, tick: 751}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_4, tick: 697}
  task_33: {agent: agent_3, tick: 599}
  task_34: {agent: agent_5, tick: 660}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_5, tick: 617}
  task_37: {agent: agent_0, tick: 509}
  task_38: {agent: agent_2, tick: 749}
  task_39: {agent: agent_2, tick: 624}
  task_40: {agent: agent_4, tick: 230}
  task_41: {agent: agent_1, tick: 518}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_1, tick: 582}
  task_44: {agent: agent_3, tick: 521}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 584}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_9, tick: 668}
  task_49: {agent: agent_8, tick: 373}
  task_50: {agent: agent_8, tick: 452}
  task_51: {agent: agent_0, tick: 546}
  task_52: {agent: agent_9, tick: 354}
  task_53: {agent: agent_9, tick: 223}
  task_54: {agent: agent_7, tick: 672}
  task_55: {agent: agent_3, tick: 252}
  task_56: {agent: agent_5, tick: 466}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_2, tick: 490}
  task_60: {agent: agent_0, tick: 631}
  task_61: {agent: agent_6, tick: 744}
  task_62: {agent: agent_0, tick: 750}
  task_63: {agent: agent_7, tick: 484}
  task_64: {agent: agent_5, tick: 364}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_7, tick: 352}
  task_67: {agent: agent_0, tick: 713}
  task_68: {agent: agent_1, tick: 677}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_4, tick: 489}
  task_71: {agent: agent_6, tick: 342}
  task_72: {agent: agent_7, tick: 626}
  task_73: {agent: agent_9, tick: 317}
  task_74: {agent: agent_3, tick: 318}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 669}
  task_77: {agent: agent_2, tick: 705}
  task_78: {agent: agent_2, tick: 571}
  task_79: {agent: agent_5, tick: 285}
  task_80: {agent: agent_8, tick: 644}
  task_81: {agent: agent_8, tick: 581}
  task_82: {agent: agent_6, tick: 237}
  task_83: {agent: agent_8, tick: 738}
  task_84: {agent: agent_2, tick: 259}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_5, tick: 232}
  task_87: {agent: agent_1, tick: 269}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_3, tick: 674}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 741}
  task_92: {agent: agent_8, tick: 515}
  task_93: {agent: agent_6, tick: 386}
  task_94: {agent: agent_3, tick: 358}
  task_95: {agent: agent_4, tick: 299}
  task_96: {agent: agent_7, tick: 728}
  task_97: {agent: agent_1, tick: 739}
  task_98: {agent: agent_3, tick: 747}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.300853888
