mission: problem_2
approach: planner
seed: 122022
makespan_ticks: 899
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 186, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 378, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 893}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_2, tick: 581}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_5, tick: 640}
  task_6: {agent: agent_1, tick: 486}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 300}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 680}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_4, tick: 793}
  task_14: {agent: agent_6, tick: 268}
  task_15: {agent: agent_3, tick: 697}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_7, tick: 609}
  task_18: {agent: agent_9, tick: 836}
  task_19: {agent: agent_5, tick: 309}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_4, tick: 897}
  task_22: {agent: agent_9, tick: 771}
  task_23: {agent: agent_1, tick: 825}
  task_24: {agent: agent_9, tick: 299}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_9, tick: 658}
  task_27: {agent: agent_5, tick: 821}
  task_28: {agent: agent_6, tick: 648}
  task_29: {agent: agent_9, tick: 574}
  task_30: {agent: agent_6, tick: 843}
  task_31: {agent: agent_7, tick: 319}
  task_32: {agent: agent_3, tick: 898}
  task_33: {agent: agent_3, tick: 370}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 674}
  task_37: {agent: agent_4, tick: 690}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_3, tick: 484}
  task_40: {agent: agent_6, tick: 581}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_2, tick: 823}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 571}
  task_45: {agent: agent_4, tick: 497}
  task_46: {agent: agent_7, tick: 541}
  task_47: {agent: agent_4, tick: 643}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_3, tick: 861}
  task_50: {agent: agent_5, tick: 800}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_4, tick: 749}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_4, tick: 842}
  task_57: {agent: agent_6, tick: 483}
  task_58: {agent: agent_3, tick: 305}
  task_59: {agent: agent_2, tick: 372}
  task_60: {agent: agent_9, tick: 372}
  task_61: {agent: agent_3, tick: 804}
  task_62: {agent: agent_7, tick: 863}
  task_63: {agent: agent_1, tick: 619}
  task_64: {agent: agent_2, tick: 647}
  task_65: {agent: agent_4, tick: 375}
  task_66: {agent: agent_7, tick: 468}
  task_67: {agent: agent_7, tick: 896}
  task_68: {agent: agent_1, tick: 530}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 373}
  task_72: {agent: agent_1, tick: 373}
  task_73: {agent: agent_6, tick: 540}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_5, tick: 579}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_2, tick: 290}
  task_78: {agent: agent_2, tick: 490}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_4, tick: 330}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_2, tick: 758}
  task_83: {agent: agent_6, tick: 779}
  task_84: {agent: agent_2, tick: 886}
  task_85: {agent: agent_9, tick: 898}
  task_86: {agent: agent_3, tick: 561}
  task_87: {agent: agent_7, tick: 797}
  task_88: {agent: agent_6, tick: 717}
  task_89: {agent: agent_6, tick: 325}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 487}
  task_92: {agent: agent_3, tick: 733}
  task_93: {agent: agent_6, tick: 878}
  task_94: {agent: agent_5, tick: 722}
  task_95: {agent: agent_5, tick: 343}
  task_96: {agent: agent_1, tick: 315}
  task_97: {agent: agent_7, tick: 697}
  task_98: {agent: agent_3, tick: 641}
  task_99: {agent: agent_5, tick: 471}
wall_time_s: 0.328844292
