mission: problem_2
approach: planner
seed: 122027
makespan_ticks: 922
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 157, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 347, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 581}
  task_1: {agent: agent_1, tick: 536}
  task_2: {agent: agent_2, tick: 920}
  task_3: {agent: agent_2, tick: 477}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_4, tick: 671}
  task_6: {agent: agent_7, tick: 676}
  task_7: {agent: agent_1, tick: 640}
  task_8: {agent: agent_9, tick: 329}
  task_9: {agent: agent_1, tick: 756}
  task_10: {agent: agent_7, tick: 770}
  task_11: {agent: agent_5, tick: 718}
  task_12: {agent: agent_0, tick: 568}
  task_13: {agent: agent_0, tick: 919}
  task_14: {agent: agent_4, tick: 343}
  task_15: {agent: agent_4, tick: 887}
  task_16: {agent: agent_8, tick: 921}
  task_17: {agent: agent_1, tick: 443}
  task_18: {agent: agent_9, tick: 693}
  task_19: {agent: agent_8, tick: 443}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_5, tick: 623}
  task_22: {agent: agent_9, tick: 629}
  task_23: {agent: agent_7, tick: 914}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_4, tick: 920}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 256}
  task_28: {agent: agent_2, tick: 540}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_2, tick: 864}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_8, tick: 271}
  task_33: {agent: agent_2, tick: 661}
  task_34: {agent: agent_4, tick: 582}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_4, tick: 614}
  task_37: {agent: agent_0, tick: 600}
  task_38: {agent: agent_6, tick: 276}
  task_39: {agent: agent_5, tick: 917}
  task_40: {agent: agent_2, tick: 696}
  task_41: {agent: agent_0, tick: 434}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 348}
  task_44: {agent: agent_5, tick: 877}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 548}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_0, tick: 889}
  task_49: {agent: agent_8, tick: 697}
  task_50: {agent: agent_8, tick: 731}
  task_51: {agent: agent_4, tick: 224}
  task_52: {agent: agent_9, tick: 529}
  task_53: {agent: agent_9, tick: 720}
  task_54: {agent: agent_7, tick: 283}
  task_55: {agent: agent_8, tick: 838}
  task_56: {agent: agent_5, tick: 667}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_5, tick: 827}
  task_60: {agent: agent_9, tick: 488}
  task_61: {agent: agent_0, tick: 800}
  task_62: {agent: agent_1, tick: 894}
  task_63: {agent: agent_1, tick: 830}
  task_64: {agent: agent_2, tick: 819}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_1, tick: 609}
  task_67: {agent: agent_0, tick: 283}
  task_68: {agent: agent_9, tick: 782}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 304}
  task_71: {agent: agent_9, tick: 910}
  task_72: {agent: agent_7, tick: 602}
  task_73: {agent: agent_0, tick: 658}
  task_74: {agent: agent_4, tick: 733}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 290}
  task_77: {agent: agent_2, tick: 597}
  task_78: {agent: agent_4, tick: 486}
  task_79: {agent: agent_8, tick: 871}
  task_80: {agent: agent_8, tick: 531}
  task_81: {agent: agent_0, tick: 468}
  task_82: {agent: agent_5, tick: 329}
  task_83: {agent: agent_0, tick: 842}
  task_84: {agent: agent_4, tick: 839}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_5, tick: 485}
  task_87: {agent: agent_1, tick: 495}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_2, tick: 430}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 851}
  task_92: {agent: agent_0, tick: 340}
  task_93: {agent: agent_2, tick: 263}
  task_94: {agent: agent_2, tick: 774}
  task_95: {agent: agent_5, tick: 445}
  task_96: {agent: agent_7, tick: 465}
  task_97: {agent: agent_1, tick: 259}
  task_98: {agent: agent_5, tick: 272}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.302657894
