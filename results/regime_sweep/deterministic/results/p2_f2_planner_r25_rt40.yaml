mission: problem_2
approach: planner
seed: 122025
makespan_ticks: 856
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 173, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 532, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 465}
  task_1: {agent: agent_7, tick: 369}
  task_2: {agent: agent_3, tick: 226}
  task_3: {agent: agent_2, tick: 280}
  task_4: {agent: agent_0, tick: 140}
  task_5: {agent: agent_6, tick: 301}
  task_6: {agent: agent_0, tick: 745}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_0, tick: 413}
  task_9: {agent: agent_1, tick: 510}
  task_10: {agent: agent_7, tick: 248}
  task_11: {agent: agent_3, tick: 441}
  task_12: {agent: agent_9, tick: 616}
  task_13: {agent: agent_9, tick: 130}
  task_14: {agent: agent_2, tick: 244}
  task_15: {agent: agent_5, tick: 363}
  task_16: {agent: agent_8, tick: 333}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_9, tick: 380}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 767}
  task_21: {agent: agent_3, tick: 334}
  task_22: {agent: agent_6, tick: 361}
  task_23: {agent: agent_5, tick: 137}
  task_24: {agent: agent_7, tick: 503}
  task_25: {agent: agent_2, tick: 407}
  task_26: {agent: agent_0, tick: 826}
  task_27: {agent: agent_5, tick: 321}
  task_28: {agent: agent_6, tick: 770}
  task_29: {agent: agent_0, tick: 523}
  task_30: {agent: agent_5, tick: 274}
  task_31: {agent: agent_1, tick: 170}
  task_32: {agent: agent_3, tick: 663}
  task_33: {agent: agent_6, tick: 708}
  task_34: {agent: agent_3, tick: 147}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 73}
  task_37: {agent: agent_0, tick: 854}
  task_38: {agent: agent_2, tick: 793}
  task_39: {agent: agent_6, tick: 78}
  task_40: {agent: agent_6, tick: 649}
  task_41: {agent: agent_7, tick: 744}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 848}
  task_44: {agent: agent_3, tick: 838}
  task_45: {agent: agent_0, tick: 642}
  task_46: {agent: agent_1, tick: 130}
  task_47: {agent: agent_9, tick: 680}
  task_48: {agent: agent_9, tick: 149}
  task_49: {agent: agent_8, tick: 531}
  task_50: {agent: agent_4, tick: 114}
  task_51: {agent: agent_8, tick: 853}
  task_52: {agent: agent_3, tick: 729}
  task_53: {agent: agent_3, tick: 103}
  task_54: {agent: agent_7, tick: 686}
  task_55: {agent: agent_8, tick: 412}
  task_56: {agent: agent_3, tick: 279}
  task_57: {agent: agent_6, tick: 609}
  task_58: {agent: agent_3, tick: 785}
  task_59: {agent: agent_6, tick: 514}
  task_60: {agent: agent_9, tick: 89}
  task_61: {agent: agent_0, tick: 358}
  task_62: {agent: agent_9, tick: 826}
  task_63: {agent: agent_7, tick: 318}
  task_64: {agent: agent_3, tick: 394}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_1, tick: 404}
  task_67: {agent: agent_7, tick: 86}
  task_68: {agent: agent_7, tick: 409}
  task_69: {agent: agent_5, tick: 522}
  task_70: {agent: agent_6, tick: 793}
  task_71: {agent: agent_0, tick: 112}
  task_72: {agent: agent_7, tick: 784}
  task_73: {agent: agent_9, tick: 511}
  task_74: {agent: agent_3, tick: 502}
  task_75: {agent: agent_3, tick: 86}
  task_76: {agent: agent_3, tick: 634}
  task_77: {agent: agent_2, tick: 855}
  task_78: {agent: agent_6, tick: 157}
  task_79: {agent: agent_8, tick: 828}
  task_80: {agent: agent_8, tick: 718}
  task_81: {agent: agent_8, tick: 131}
  task_82: {agent: agent_2, tick: 612}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_2, tick: 678}
  task_85: {agent: agent_9, tick: 314}
  task_86: {agent: agent_8, tick: 775}
  task_87: {agent: agent_7, tick: 631}
  task_88: {agent: agent_6, tick: 850}
  task_89: {agent: agent_2, tick: 748}
  task_90: {agent: agent_2, tick: 477}
  task_91: {agent: agent_4, tick: 69}
  task_92: {agent: agent_0, tick: 288}
  task_93: {agent: agent_2, tick: 349}
  task_94: {agent: agent_6, tick: 415}
  task_95: {agent: agent_8, tick: 103}
  task_96: {agent: agent_1, tick: 324}
  task_97: {agent: agent_9, tick: 404}
  task_98: {agent: agent_5, tick: 431}
  task_99: {agent: agent_8, tick: 266}
wall_time_s: 0.315076444
