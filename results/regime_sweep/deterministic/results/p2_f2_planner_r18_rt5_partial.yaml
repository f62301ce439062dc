mission: problem_2
approach: planner
seed: 122018
makespan_ticks: 685
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 237, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_0, tick: 479, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 445}
  task_1: {agent: agent_7, tick: 303}
  task_2: {agent: agent_3, tick: 195}
  task_3: {agent: agent_2, tick: 435}
  task_4: {agent: agent_9, tick: 58}
  task_5: {agent: agent_6, tick: 601}
  task_6: {agent: agent_7, tick: 657}
  task_7: {agent: agent_7, tick: 127}
  task_8: {agent: agent_0, tick: 681}
  task_9: {agent: agent_1, tick: 544}
  task_10: {agent: agent_1, tick: 451}
  task_11: {agent: agent_4, tick: 364}
  task_12: {agent: agent_0, tick: 104}
  task_13: {agent: agent_3, tick: 64}
  task_14: {agent: agent_2, tick: 469}
  task_15: {agent: agent_5, tick: 427}
  task_16: {agent: agent_4, tick: 670}
  task_17: {agent: agent_7, tick: 593}
  task_18: {agent: agent_6, tick: 668}
  task_19: {agent: agent_5, tick: 610}
  task_20: {agent: agent_9, tick: 308}
  task_21: {agent: agent_3, tick: 118}
  task_22: {agent: agent_6, tick: 543}
  task_23: {agent: agent_1, tick: 304}
  task_24: {agent: agent_7, tick: 406}
  task_25: {agent: agent_5, tick: 342}
  task_26: {agent: agent_0, tick: 199}
  task_27: {agent: agent_5, tick: 313}
  task_28: {agent: agent_6, tick: 61}
  task_29: {agent: agent_0, tick: 565}
  task_30: {agent: agent_5, tick: 93}
  task_31: {agent: agent_1, tick: 344}
  task_32: {agent: agent_4, tick: 540}
  task_33: {agent: agent_3, tick: 629}
  task_34: {agent: agent_8, tick: 196}
  task_35: {agent: agent_4, tick: 474}
  task_36: {agent: agent_4, tick: 403}
  task_37: {agent: agent_6, tick: 292}
  task_38: {agent: agent_2, tick: 392}
  task_39: {agent: agent_2, tick: 684}
  task_40: {agent: agent_2, tick: 582}
  task_41: {agent: agent_7, tick: 99}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 59}
  task_44: {agent: agent_3, tick: 677}
  task_45: {agent: agent_3, tick: 387}
  task_46: {agent: agent_7, tick: 525}
  task_47: {agent: agent_9, tick: 389}
  task_48: {agent: agent_9, tick: 555}
  task_49: {agent: agent_8, tick: 350}
  task_50: {agent: agent_8, tick: 289}
  task_51: {agent: agent_6, tick: 177}
  task_52: {agent: agent_6, tick: 204}
  task_53: {agent: agent_9, tick: 510}
  task_54: {agent: agent_0, tick: 59}
  task_55: {agent: agent_8, tick: 130}
  task_56: {agent: agent_3, tick: 162}
  task_57: {agent: agent_2, tick: 619}
  task_58: {agent: agent_4, tick: 238}
  task_59: {agent: agent_6, tick: 150}
  task_60: {agent: agent_0, tick: 288}
  task_61: {agent: agent_0, tick: 418}
  task_62: {agent: agent_1, tick: 142}
  task_63: {agent: agent_5, tick: 388}
  task_64: {agent: agent_5, tick: 160}
  task_65: {agent: agent_5, tick: 540}
  task_66: {agent: agent_5, tick: 643}
  task_67: {agent: agent_7, tick: 178}
  task_68: {agent: agent_9, tick: 114}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 342}
  task_71: {agent: agent_4, tick: 585}
  task_72: {agent: agent_5, tick: 673}
  task_73: {agent: agent_6, tick: 350}
  task_74: {agent: agent_5, tick: 214}
  task_75: {agent: agent_4, tick: 450}
  task_76: {agent: agent_4, tick: 140}
  task_77: {agent: agent_2, tick: 537}
  task_78: {agent: agent_6, tick: 422}
  task_79: {agent: agent_4, tick: 177}
  task_80: {agent: agent_8, tick: 645}
  task_81: {agent: agent_8, tick: 583}
  task_82: {agent: agent_5, tick: 480}
  task_83: {agent: agent_0, tick: 339}
  task_84: {agent: agent_4, tick: 73}
  task_85: {agent: agent_9, tick: 660}
  task_86: {agent: agent_3, tick: 540}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_2, tick: 308}
  task_89: {agent: agent_2, tick: 237}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 183}
  task_92: {agent: agent_0, tick: 477}
  task_93: {agent: agent_5, tick: 64}
  task_94: {agent: agent_4, tick: 316}
  task_95: {agent: agent_8, tick: 683}
  task_96: {agent: agent_0, tick: 150}
  task_97: {agent: agent_7, tick: 458}
  task_98: {agent: agent_8, tick: 544}
  task_99: {agent: agent_3, tick: 449}
wall_time_s: 0.319399074
