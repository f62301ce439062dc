mission: problem_2
approach: adaptive
seed: 122022
makespan_ticks: 816
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 186, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 510, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 391}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_6, tick: 429}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_4, tick: 815}
  task_6: {agent: agent_7, tick: 477}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 372}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 479}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_8, tick: 250}
  task_14: {agent: agent_2, tick: 427}
  task_15: {agent: agent_8, tick: 731}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_0, tick: 605}
  task_18: {agent: agent_6, tick: 402}
  task_19: {agent: agent_3, tick: 637}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_4, tick: 633}
  task_22: {agent: agent_4, tick: 757}
  task_23: {agent: agent_9, tick: 258}
  task_24: {agent: agent_1, tick: 650}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_4, tick: 363}
  task_27: {agent: agent_3, tick: 320}
  task_28: {agent: agent_2, tick: 616}
  task_29: {agent: agent_3, tick: 413}
  task_30: {agent: agent_4, tick: 575}
  task_31: {agent: agent_1, tick: 704}
  task_32: {agent: agent_3, tick: 334}
  task_33: {agent: agent_2, tick: 276}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 809}
  task_37: {agent: agent_6, tick: 244}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_2, tick: 681}
  task_40: {agent: agent_2, tick: 379}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_3, tick: 769}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 315}
  task_45: {agent: agent_6, tick: 794}
  task_46: {agent: agent_1, tick: 379}
  task_47: {agent: agent_6, tick: 716}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_8, tick: 811}
  task_50: {agent: agent_5, tick: 574}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_6, tick: 330}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_4, tick: 677}
  task_57: {agent: agent_6, tick: 281}
  task_58: {agent: agent_8, tick: 621}
  task_59: {agent: agent_2, tick: 346}
  task_60: {agent: agent_4, tick: 450}
  task_61: {agent: agent_0, tick: 424}
  task_62: {agent: agent_7, tick: 241}
  task_63: {agent: agent_7, tick: 329}
  task_64: {agent: agent_5, tick: 684}
  task_65: {agent: agent_5, tick: 395}
  task_66: {agent: agent_9, tick: 632}
  task_67: {agent: agent_7, tick: 376}
  task_68: {agent: agent_7, tick: 665}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_3, tick: 303}
  task_72: {agent: agent_8, tick: 322}
  task_73: {agent: agent_6, tick: 635}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_5, tick: 766}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_4, tick: 262}
  task_78: {agent: agent_2, tick: 760}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_5, tick: 350}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_3, tick: 704}
  task_83: {agent: agent_8, tick: 688}
  task_84: {agent: agent_5, tick: 479}
  task_85: {agent: agent_6, tick: 495}
  task_86: {agent: agent_3, tick: 557}
  task_87: {agent: agent_7, tick: 607}
  task_88: {agent: agent_3, tick: 476}
  task_89: {agent: agent_2, tick: 483}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 281}
  task_92: {agent: agent_3, tick: 814}
  task_93: {agent: agent_5, tick: 619}
  task_94: {agent: agent_5, tick: 726}
  task_95: {agent: agent_8, tick: 433}
  task_96: {agent: agent_1, tick: 295}
  task_97: {agent: agent_7, tick: 727}
  task_98: {agent: agent_5, tick: 262}
  task_99: {agent: agent_8, tick: 496}
wall_time_s: 0.330748662
