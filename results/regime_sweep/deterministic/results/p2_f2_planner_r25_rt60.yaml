mission: problem_2
approach: planner
seed: 122025
makespan_ticks: 896
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 173, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 552, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 485}
  task_1: {agent: agent_7, tick: 389}
  task_2: {agent: agent_3, tick: 246}
  task_3: {agent: agent_2, tick: 300}
  task_4: {agent: agent_0, tick: 140}
  task_5: {agent: agent_6, tick: 321}
  task_6: {agent: agent_0, tick: 785}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_0, tick: 433}
  task_9: {agent: agent_1, tick: 530}
  task_10: {agent: agent_7, tick: 268}
  task_11: {agent: agent_3, tick: 461}
  task_12: {agent: agent_9, tick: 656}
  task_13: {agent: agent_9, tick: 130}
  task_14: {agent: agent_2, tick: 264}
  task_15: {agent: agent_5, tick: 383}
  task_16: {agent: agent_8, tick: 353}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_9, tick: 400}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 807}
  task_21: {agent: agent_3, tick: 354}
  task_22: {agent: agent_6, tick: 381}
  task_23: {agent: agent_5, tick: 137}
  task_24: {agent: agent_7, tick: 523}
  task_25: {agent: agent_2, tick: 427}
  task_26: {agent: agent_0, tick: 866}
  task_27: {agent: agent_5, tick: 341}
  task_28: {agent: agent_6, tick: 810}
  task_29: {agent: agent_0, tick: 543}
  task_30: {agent: agent_5, tick: 294}
  task_31: {agent: agent_1, tick: 170}
  task_32: {agent: agent_3, tick: 703}
  task_33: {agent: agent_6, tick: 748}
  task_34: {agent: agent_3, tick: 147}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 73}
  task_37: {agent: agent_0, tick: 894}
  task_38: {agent: agent_2, tick: 833}
  task_39: {agent: agent_6, tick: 78}
  task_40: {agent: agent_6, tick: 689}
  task_41: {agent: agent_7, tick: 784}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 888}
  task_44: {agent: agent_3, tick: 878}
  task_45: {agent: agent_0, tick: 682}
  task_46: {agent: agent_1, tick: 130}
  task_47: {agent: agent_9, tick: 720}
  task_48: {agent: agent_9, tick: 149}
  task_49: {agent: agent_8, tick: 551}
  task_50: {agent: agent_4, tick: 114}
  task_51: {agent: agent_8, tick: 893}
  task_52: {agent: agent_3, tick: 769}
  task_53: {agent: agent_3, tick: 103}
  task_54: {agent: agent_7, tick: 726}
  task_55: {agent: agent_8, tick: 432}
  task_56: {agent: agent_3, tick: 299}
  task_57: {agent: agent_6, tick: 649}
  task_58: {agent: agent_3, tick: 825}
  task_59: {agent: agent_6, tick: 534}
  task_60: {agent: agent_9, tick: 89}
  task_61: {agent: agent_0, tick: 378}
  task_62: {agent: agent_9, tick: 866}
  task_63: {agent: agent_7, tick: 338}
  task_64: {agent: agent_3, tick: 414}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_1, tick: 424}
  task_67: {agent: agent_7, tick: 86}
  task_68: {agent: agent_7, tick: 429}
  task_69: {agent: agent_5, tick: 542}
  task_70: {agent: agent_6, tick: 833}
  task_71: {agent: agent_0, tick: 112}
  task_72: {agent: agent_7, tick: 824}
  task_73: {agent: agent_9, tick: 531}
  task_74: {agent: agent_3, tick: 522}
  task_75: {agent: agent_3, tick: 86}
  task_76: {agent: agent_3, tick: 674}
  task_77: {agent: agent_2, tick: 895}
  task_78: {agent: agent_6, tick: 157}
  task_79: {agent: agent_8, tick: 868}
  task_80: {agent: agent_8, tick: 758}
  task_81: {agent: agent_8, tick: 131}
  task_82: {agent: agent_2, tick: 652}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_2, tick: 718}
  task_85: {agent: agent_9, tick: 334}
  task_86: {agent: agent_8, tick: 815}
  task_87: {agent: agent_7, tick: 671}
  task_88: {agent: agent_6, tick: 890}
  task_89: {agent: agent_2, tick: 788}
  task_90: {agent: agent_2, tick: 497}
  task_91: {agent: agent_4, tick: 69}
  task_92: {agent: agent_0, tick: 308}
  task_93: {agent: agent_2, tick: 369}
  task_94: {agent: agent_6, tick: 435}
  task_95: {agent: agent_8, tick: 103}
  task_96: {agent: agent_1, tick: 344}
  task_97: {agent: agent_9, tick: 424}
  task_98: {agent: agent_5, tick: 451}
  task_99: {agent: agent_8, tick: 286}
wall_time_s: 0.332570389
