mission: problem_2
approach: planner
seed: 122018
makespan_ticks: 908
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 237, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 546, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 541}
  task_1: {agent: agent_7, tick: 879}
  task_2: {agent: agent_3, tick: 195}
  task_3: {agent: agent_6, tick: 337}
  task_4: {agent: agent_9, tick: 58}
  task_5: {agent: agent_2, tick: 881}
  task_6: {agent: agent_1, tick: 388}
  task_7: {agent: agent_7, tick: 127}
  task_8: {agent: agent_0, tick: 454}
  task_9: {agent: agent_1, tick: 471}
  task_10: {agent: agent_1, tick: 746}
  task_11: {agent: agent_5, tick: 491}
  task_12: {agent: agent_0, tick: 104}
  task_13: {agent: agent_3, tick: 64}
  task_14: {agent: agent_4, tick: 633}
  task_15: {agent: agent_3, tick: 495}
  task_16: {agent: agent_5, tick: 807}
  task_17: {agent: agent_7, tick: 689}
  task_18: {agent: agent_4, tick: 787}
  task_19: {agent: agent_8, tick: 446}
  task_20: {agent: agent_4, tick: 531}
  task_21: {agent: agent_3, tick: 118}
  task_22: {agent: agent_4, tick: 845}
  task_23: {agent: agent_7, tick: 528}
  task_24: {agent: agent_7, tick: 455}
  task_25: {agent: agent_6, tick: 789}
  task_26: {agent: agent_0, tick: 199}
  task_27: {agent: agent_3, tick: 377}
  task_28: {agent: agent_6, tick: 61}
  task_29: {agent: agent_8, tick: 381}
  task_30: {agent: agent_5, tick: 93}
  task_31: {agent: agent_0, tick: 544}
  task_32: {agent: agent_5, tick: 359}
  task_33: {agent: agent_2, tick: 776}
  task_34: {agent: agent_8, tick: 196}
  task_35: {agent: agent_5, tick: 724}
  task_36: {agent: agent_4, tick: 726}
  task_37: {agent: agent_4, tick: 330}
  task_38: {agent: agent_2, tick: 521}
  task_39: {agent: agent_2, tick: 694}
  task_40: {agent: agent_2, tick: 465}
  task_41: {agent: agent_7, tick: 99}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 59}
  task_44: {agent: agent_4, tick: 372}
  task_45: {agent: agent_3, tick: 906}
  task_46: {agent: agent_7, tick: 369}
  task_47: {agent: agent_4, tick: 445}
  task_48: {agent: agent_0, tick: 500}
  task_49: {agent: agent_8, tick: 907}
  task_50: {agent: agent_5, tick: 398}
  task_51: {agent: agent_6, tick: 177}
  task_52: {agent: agent_6, tick: 204}
  task_53: {agent: agent_6, tick: 476}
  task_54: {agent: agent_0, tick: 59}
  task_55: {agent: agent_8, tick: 130}
  task_56: {agent: agent_3, tick: 162}
  task_57: {agent: agent_6, tick: 687}
  task_58: {agent: agent_4, tick: 238}
  task_59: {agent: agent_6, tick: 150}
  task_60: {agent: agent_0, tick: 343}
  task_61: {agent: agent_8, tick: 849}
  task_62: {agent: agent_1, tick: 142}
  task_63: {agent: agent_7, tick: 828}
  task_64: {agent: agent_5, tick: 160}
  task_65: {agent: agent_5, tick: 873}
  task_66: {agent: agent_7, tick: 735}
  task_67: {agent: agent_7, tick: 178}
  task_68: {agent: agent_9, tick: 114}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_3, tick: 852}
  task_71: {agent: agent_6, tick: 849}
  task_72: {agent: agent_1, tick: 635}
  task_73: {agent: agent_6, tick: 656}
  task_74: {agent: agent_5, tick: 214}
  task_75: {agent: agent_5, tick: 644}
  task_76: {agent: agent_4, tick: 140}
  task_77: {agent: agent_6, tick: 404}
  task_78: {agent: agent_2, tick: 410}
  task_79: {agent: agent_4, tick: 177}
  task_80: {agent: agent_3, tick: 807}
  task_81: {agent: agent_3, tick: 696}
  task_82: {agent: agent_3, tick: 455}
  task_83: {agent: agent_3, tick: 400}
  task_84: {agent: agent_4, tick: 73}
  task_85: {agent: agent_4, tick: 906}
  task_86: {agent: agent_8, tick: 720}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_3, tick: 740}
  task_89: {agent: agent_2, tick: 237}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 183}
  task_92: {agent: agent_6, tick: 906}
  task_93: {agent: agent_5, tick: 64}
  task_94: {agent: agent_5, tick: 538}
  task_95: {agent: agent_5, tick: 903}
  task_96: {agent: agent_0, tick: 150}
  task_97: {agent: agent_5, tick: 685}
  task_98: {agent: agent_8, tick: 507}
  task_99: {agent: agent_8, tick: 687}
wall_time_s: 0.321946001
