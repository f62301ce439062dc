mission: problem_2
approach: planner
seed: 122027
makespan_ticks: 698
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 157, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_6, tick: 355, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 684}
  task_1: {agent: agent_0, tick: 636}
  task_2: {agent: agent_5, tick: 533}
  task_3: {agent: agent_2, tick: 318}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_5, tick: 657}
  task_6: {agent: agent_1, tick: 293}
  task_7: {agent: agent_0, tick: 218}
  task_8: {agent: agent_6, tick: 448}
  task_9: {agent: agent_7, tick: 563}
  task_10: {agent: agent_9, tick: 678}
  task_11: {agent: agent_5, tick: 431}
  task_12: {agent: agent_0, tick: 303}
  task_13: {agent: agent_0, tick: 687}
  task_14: {agent: agent_2, tick: 283}
  task_15: {agent: agent_8, tick: 243}
  task_16: {agent: agent_3, tick: 593}
  task_17: {agent: agent_7, tick: 474}
  task_18: {agent: agent_0, tick: 528}
  task_19: {agent: agent_4, tick: 334}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_8, tick: 457}
  task_22: {agent: agent_6, tick: 674}
  task_23: {agent: agent_7, tick: 188}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_6, tick: 233}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 263}
  task_28: {agent: agent_2, tick: 573}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_5, tick: 477}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_3, tick: 643}
  task_33: {agent: agent_2, tick: 462}
  task_34: {agent: agent_8, tick: 524}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_5, tick: 600}
  task_37: {agent: agent_3, tick: 531}
  task_38: {agent: agent_4, tick: 515}
  task_39: {agent: agent_3, tick: 485}
  task_40: {agent: agent_4, tick: 192}
  task_41: {agent: agent_9, tick: 436}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_1, tick: 489}
  task_44: {agent: agent_3, tick: 445}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_9, tick: 362}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_0, tick: 657}
  task_49: {agent: agent_8, tick: 335}
  task_50: {agent: agent_8, tick: 369}
  task_51: {agent: agent_0, tick: 429}
  task_52: {agent: agent_9, tick: 316}
  task_53: {agent: agent_9, tick: 185}
  task_54: {agent: agent_7, tick: 678}
  task_55: {agent: agent_3, tick: 214}
  task_56: {agent: agent_5, tick: 380}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_2, tick: 398}
  task_60: {agent: agent_0, tick: 605}
  task_61: {agent: agent_6, tick: 500}
  task_62: {agent: agent_9, tick: 509}
  task_63: {agent: agent_9, tick: 617}
  task_64: {agent: agent_5, tick: 326}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_7, tick: 291}
  task_67: {agent: agent_9, tick: 542}
  task_68: {agent: agent_1, tick: 584}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_4, tick: 543}
  task_71: {agent: agent_6, tick: 293}
  task_72: {agent: agent_7, tick: 423}
  task_73: {agent: agent_9, tick: 279}
  task_74: {agent: agent_3, tick: 280}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_8, tick: 614}
  task_77: {agent: agent_2, tick: 523}
  task_78: {agent: agent_2, tick: 673}
  task_79: {agent: agent_5, tick: 247}
  task_80: {agent: agent_4, tick: 634}
  task_81: {agent: agent_9, tick: 471}
  task_82: {agent: agent_6, tick: 188}
  task_83: {agent: agent_6, tick: 542}
  task_84: {agent: agent_2, tick: 221}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_5, tick: 194}
  task_87: {agent: agent_1, tick: 231}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_4, tick: 471}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_8, tick: 689}
  task_92: {agent: agent_3, tick: 697}
  task_93: {agent: agent_6, tick: 337}
  task_94: {agent: agent_3, tick: 320}
  task_95: {agent: agent_4, tick: 261}
  task_96: {agent: agent_1, tick: 686}
  task_97: {agent: agent_5, tick: 569}
  task_98: {agent: agent_4, tick: 395}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.534698146
