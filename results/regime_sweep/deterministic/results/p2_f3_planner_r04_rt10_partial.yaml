mission: problem_2
approach: planner
seed: 123004
makespan_ticks: 744
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 193, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_8, tick: 520, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_4, tick: 611, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 228}
  task_1: {agent: agent_9, tick: 280}
  task_2: {agent: agent_5, tick: 395}
  task_3: {agent: agent_5, tick: 308}
  task_4: {agent: agent_9, tick: 596}
  task_5: {agent: agent_3, tick: 506}
  task_6: {agent: agent_7, tick: 349}
  task_7: {agent: agent_0, tick: 561}
  task_8: {agent: agent_6, tick: 507}
  task_9: {agent: agent_1, tick: 653}
  task_10: {agent: agent_1, tick: 591}
  task_11: {agent: agent_3, tick: 697}
  task_12: {agent: agent_0, tick: 655}
  task_13: {agent: agent_4, tick: 273}
  task_14: {agent: agent_5, tick: 272}
  task_15: {agent: agent_8, tick: 292}
  task_16: {agent: agent_5, tick: 56}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_9, tick: 432}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 91}
  task_21: {agent: agent_4, tick: 247}
  task_22: {agent: agent_3, tick: 581}
  task_23: {agent: agent_7, tick: 673}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_6, tick: 562}
  task_26: {agent: agent_0, tick: 295}
  task_27: {agent: agent_8, tick: 312}
  task_28: {agent: agent_2, tick: 579}
  task_29: {agent: agent_9, tick: 668}
  task_30: {agent: agent_3, tick: 743}
  task_31: {agent: agent_7, tick: 489}
  task_32: {agent: agent_4, tick: 655}
  task_33: {agent: agent_2, tick: 509}
  task_34: {agent: agent_4, tick: 470}
  task_35: {agent: agent_4, tick: 97}
  task_36: {agent: agent_3, tick: 647}
  task_37: {agent: agent_0, tick: 134}
  task_38: {agent: agent_2, tick: 727}
  task_39: {agent: agent_2, tick: 427}
  task_40: {agent: agent_2, tick: 229}
  task_41: {agent: agent_5, tick: 554}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_0, tick: 378}
  task_44: {agent: agent_3, tick: 389}
  task_45: {agent: agent_0, tick: 431}
  task_46: {agent: agent_5, tick: 456}
  task_47: {agent: agent_0, tick: 88}
  task_48: {agent: agent_9, tick: 250}
  task_49: {agent: agent_4, tick: 734}
  task_50: {agent: agent_8, tick: 348}
  task_51: {agent: agent_3, tick: 246}
  task_52: {agent: agent_0, tick: 238}
  task_53: {agent: agent_3, tick: 84}
  task_54: {agent: agent_7, tick: 184}
  task_55: {agent: agent_4, tick: 404}
  task_56: {agent: agent_8, tick: 716}
  task_57: {agent: agent_3, tick: 341}
  task_58: {agent: agent_3, tick: 308}
  task_59: {agent: agent_2, tick: 294}
  task_60: {agent: agent_9, tick: 338}
  task_61: {agent: agent_9, tick: 194}
  task_62: {agent: agent_5, tick: 656}
  task_63: {agent: agent_1, tick: 246}
  task_64: {agent: agent_4, tick: 146}
  task_65: {agent: agent_5, tick: 589}
  task_66: {agent: agent_7, tick: 265}
  task_67: {agent: agent_0, tick: 499}
  task_68: {agent: agent_7, tick: 394}
  task_69: {agent: agent_4, tick: 612}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_6, tick: 311}
  task_72: {agent: agent_1, tick: 102}
  task_73: {agent: agent_0, tick: 193}
  task_74: {agent: agent_3, tick: 140}
  task_75: {agent: agent_3, tick: 67}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 683}
  task_78: {agent: agent_2, tick: 375}
  task_79: {agent: agent_4, tick: 337}
  task_80: {agent: agent_8, tick: 169}
  task_81: {agent: agent_8, tick: 106}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_9, tick: 114}
  task_84: {agent: agent_6, tick: 252}
  task_85: {agent: agent_9, tick: 495}
  task_86: {agent: agent_5, tick: 112}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_5, tick: 715}
  task_89: {agent: agent_6, tick: 145}
  task_90: {agent: agent_6, tick: 696}
  task_91: {agent: agent_6, tick: 387}
  task_92: {agent: agent_6, tick: 607}
  task_93: {agent: agent_6, tick: 417}
  task_94: {agent: agent_3, tick: 180}
  task_95: {agent: agent_8, tick: 488}
  task_96: {agent: agent_0, tick: 701}
  task_97: {agent: agent_7, tick: 456}
  task_98: {agent: agent_8, tick: 442}
  task_99: {agent: agent_5, tick: 171}
wall_time_s: 0.365864623
