mission: problem_2
approach: planner
seed: 122006
makespan_ticks: 705
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 297, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_5, tick: 496, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 486}
  task_1: {agent: agent_7, tick: 155}
  task_2: {agent: agent_6, tick: 557}
  task_3: {agent: agent_5, tick: 644}
  task_4: {agent: agent_8, tick: 285}
  task_5: {agent: agent_6, tick: 629}
  task_6: {agent: agent_1, tick: 75}
  task_7: {agent: agent_7, tick: 606}
  task_8: {agent: agent_9, tick: 628}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 169}
  task_11: {agent: agent_4, tick: 671}
  task_12: {agent: agent_0, tick: 104}
  task_13: {agent: agent_4, tick: 703}
  task_14: {agent: agent_3, tick: 568}
  task_15: {agent: agent_8, tick: 371}
  task_16: {agent: agent_8, tick: 253}
  task_17: {agent: agent_1, tick: 363}
  task_18: {agent: agent_0, tick: 367}
  task_19: {agent: agent_8, tick: 613}
  task_20: {agent: agent_9, tick: 360}
  task_21: {agent: agent_3, tick: 201}
  task_22: {agent: agent_0, tick: 294}
  task_23: {agent: agent_0, tick: 433}
  task_24: {agent: agent_7, tick: 407}
  task_25: {agent: agent_2, tick: 434}
  task_26: {agent: agent_6, tick: 265}
  task_27: {agent: agent_3, tick: 415}
  task_28: {agent: agent_6, tick: 406}
  task_29: {agent: agent_8, tick: 125}
  task_30: {agent: agent_2, tick: 368}
  task_31: {agent: agent_1, tick: 436}
  task_32: {agent: agent_8, tick: 323}
  task_33: {agent: agent_5, tick: 432}
  task_34: {agent: agent_3, tick: 704}
  task_35: {agent: agent_5, tick: 294}
  task_36: {agent: agent_3, tick: 661}
  task_37: {agent: agent_6, tick: 703}
  task_38: {agent: agent_6, tick: 448}
  task_39: {agent: agent_6, tick: 138}
  task_40: {agent: agent_5, tick: 372}
  task_41: {agent: agent_7, tick: 496}
  task_42: {agent: agent_4, tick: 395}
  task_43: {agent: agent_7, tick: 569}
  task_44: {agent: agent_5, tick: 62}
  task_45: {agent: agent_9, tick: 433}
  task_46: {agent: agent_1, tick: 630}
  task_47: {agent: agent_6, tick: 89}
  task_48: {agent: agent_9, tick: 675}
  task_49: {agent: agent_3, tick: 359}
  task_50: {agent: agent_3, tick: 393}
  task_51: {agent: agent_0, tick: 476}
  task_52: {agent: agent_8, tick: 195}
  task_53: {agent: agent_3, tick: 84}
  task_54: {agent: agent_0, tick: 59}
  task_55: {agent: agent_5, tick: 263}
  task_56: {agent: agent_3, tick: 146}
  task_57: {agent: agent_5, tick: 473}
  task_58: {agent: agent_5, tick: 200}
  task_59: {agent: agent_5, tick: 149}
  task_60: {agent: agent_0, tick: 691}
  task_61: {agent: agent_9, tick: 159}
  task_62: {agent: agent_8, tick: 650}
  task_63: {agent: agent_1, tick: 556}
  task_64: {agent: agent_2, tick: 279}
  task_65: {agent: agent_2, tick: 562}
  task_66: {agent: agent_7, tick: 644}
  task_67: {agent: agent_8, tick: 684}
  task_68: {agent: agent_0, tick: 641}
  task_69: {agent: agent_4, tick: 445}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 547}
  task_72: {agent: agent_7, tick: 209}
  task_73: {agent: agent_0, tick: 561}
  task_74: {agent: agent_5, tick: 570}
  task_75: {agent: agent_3, tick: 67}
  task_76: {agent: agent_4, tick: 549}
  task_77: {agent: agent_6, tick: 356}
  task_78: {agent: agent_6, tick: 217}
  task_79: {agent: agent_8, tick: 169}
  task_80: {agent: agent_4, tick: 245}
  task_81: {agent: agent_4, tick: 264}
  task_82: {agent: agent_2, tick: 700}
  task_83: {agent: agent_9, tick: 79}
  task_84: {agent: agent_2, tick: 156}
  task_85: {agent: agent_0, tick: 235}
  task_86: {agent: agent_4, tick: 138}
  task_87: {agent: agent_1, tick: 278}
  task_88: {agent: agent_2, tick: 612}
  task_89: {agent: agent_5, tick: 704}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_8, tick: 468}
  task_92: {agent: agent_9, tick: 218}
  task_93: {agent: agent_2, tick: 214}
  task_94: {agent: agent_4, tick: 623}
  task_95: {agent: agent_4, tick: 170}
  task_96: {agent: agent_7, tick: 288}
  task_97: {agent: agent_1, tick: 685}
  task_98: {agent: agent_8, tick: 55}
  task_99: {agent: agent_4, tick: 105}
wall_time_s: 0.358929643
