mission: problem_2
approach: planner
seed: 122010
makespan_ticks: 739
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 234, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 581, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 403}
  task_1: {agent: agent_5, tick: 501}
  task_2: {agent: agent_6, tick: 716}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 542}
  task_5: {agent: agent_2, tick: 520}
  task_6: {agent: agent_1, tick: 162}
  task_7: {agent: agent_8, tick: 655}
  task_8: {agent: agent_0, tick: 467}
  task_9: {agent: agent_0, tick: 402}
  task_10: {agent: agent_0, tick: 738}
  task_11: {agent: agent_5, tick: 355}
  task_12: {agent: agent_9, tick: 397}
  task_13: {agent: agent_3, tick: 543}
  task_14: {agent: agent_5, tick: 77}
  task_15: {agent: agent_3, tick: 682}
  task_16: {agent: agent_4, tick: 505}
  task_17: {agent: agent_7, tick: 582}
  task_18: {agent: agent_0, tick: 234}
  task_19: {agent: agent_8, tick: 150}
  task_20: {agent: agent_0, tick: 79}
  task_21: {agent: agent_5, tick: 456}
  task_22: {agent: agent_0, tick: 292}
  task_23: {agent: agent_7, tick: 221}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_5, tick: 558}
  task_26: {agent: agent_6, tick: 206}
  task_27: {agent: agent_8, tick: 331}
  task_28: {agent: agent_4, tick: 562}
  task_29: {agent: agent_8, tick: 714}
  task_30: {agent: agent_3, tick: 100}
  task_31: {agent: agent_7, tick: 144}
  task_32: {agent: agent_8, tick: 270}
  task_33: {agent: agent_6, tick: 272}
  task_34: {agent: agent_3, tick: 178}
  task_35: {agent: agent_3, tick: 584}
  task_36: {agent: agent_5, tick: 275}
  task_37: {agent: agent_9, tick: 483}
  task_38: {agent: agent_4, tick: 735}
  task_39: {agent: agent_4, tick: 628}
  task_40: {agent: agent_6, tick: 411}
  task_41: {agent: agent_0, tick: 630}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 493}
  task_44: {agent: agent_4, tick: 660}
  task_45: {agent: agent_4, tick: 197}
  task_46: {agent: agent_0, tick: 145}
  task_47: {agent: agent_4, tick: 359}
  task_48: {agent: agent_3, tick: 76}
  task_49: {agent: agent_5, tick: 627}
  task_50: {agent: agent_8, tick: 310}
  task_51: {agent: agent_3, tick: 373}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_3, tick: 197}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 157}
  task_56: {agent: agent_5, tick: 401}
  task_57: {agent: agent_2, tick: 587}
  task_58: {agent: agent_4, tick: 444}
  task_59: {agent: agent_6, tick: 158}
  task_60: {agent: agent_3, tick: 428}
  task_61: {agent: agent_0, tick: 518}
  task_62: {agent: agent_8, tick: 528}
  task_63: {agent: agent_7, tick: 385}
  task_64: {agent: agent_2, tick: 416}
  task_65: {agent: agent_2, tick: 295}
  task_66: {agent: agent_7, tick: 652}
  task_67: {agent: agent_8, tick: 561}
  task_68: {agent: agent_7, tick: 296}
  task_69: {agent: agent_3, tick: 476}
  task_70: {agent: agent_4, tick: 143}
  task_71: {agent: agent_9, tick: 159}
  task_72: {agent: agent_7, tick: 611}
  task_73: {agent: agent_9, tick: 542}
  task_74: {agent: agent_5, tick: 224}
  task_75: {agent: agent_5, tick: 734}
  task_76: {agent: agent_8, tick: 229}
  task_77: {agent: agent_6, tick: 77}
  task_78: {agent: agent_6, tick: 356}
  task_79: {agent: agent_3, tick: 348}
  task_80: {agent: agent_8, tick: 483}
  task_81: {agent: agent_6, tick: 569}
  task_82: {agent: agent_2, tick: 203}
  task_83: {agent: agent_9, tick: 103}
  task_84: {agent: agent_6, tick: 510}
  task_85: {agent: agent_9, tick: 286}
  task_86: {agent: agent_4, tick: 125}
  task_87: {agent: agent_7, tick: 719}
  task_88: {agent: agent_2, tick: 691}
  task_89: {agent: agent_4, tick: 76}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_3, tick: 295}
  task_92: {agent: agent_0, tick: 578}
  task_93: {agent: agent_3, tick: 65}
  task_94: {agent: agent_2, tick: 458}
  task_95: {agent: agent_4, tick: 265}
  task_96: {agent: agent_9, tick: 443}
  task_97: {agent: agent_5, tick: 301}
  task_98: {agent: agent_8, tick: 611}
  task_99: {agent: agent_8, tick: 74}
wall_time_s: 0.325761251
