mission: problem_2
approach: planner
seed: 122025
makespan_ticks: 816
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 173, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 512, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 445}
  task_1: {agent: agent_7, tick: 349}
  task_2: {agent: agent_3, tick: 206}
  task_3: {agent: agent_2, tick: 260}
  task_4: {agent: agent_0, tick: 140}
  task_5: {agent: agent_6, tick: 281}
  task_6: {agent: agent_0, tick: 705}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_0, tick: 393}
  task_9: {agent: agent_1, tick: 490}
  task_10: {agent: agent_7, tick: 228}
  task_11: {agent: agent_3, tick: 421}
  task_12: {agent: agent_9, tick: 576}
  task_13: {agent: agent_9, tick: 130}
  task_14: {agent: agent_2, tick: 224}
  task_15: {agent: agent_5, tick: 343}
  task_16: {agent: agent_8, tick: 313}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_9, tick: 360}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 727}
  task_21: {agent: agent_3, tick: 314}
  task_22: {agent: agent_6, tick: 341}
  task_23: {agent: agent_5, tick: 137}
  task_24: {agent: agent_7, tick: 483}
  task_25: {agent: agent_2, tick: 387}
  task_26: {agent: agent_0, tick: 786}
  task_27: {agent: agent_5, tick: 301}
  task_28: {agent: agent_6, tick: 730}
  task_29: {agent: agent_0, tick: 503}
  task_30: {agent: agent_5, tick: 254}
  task_31: {agent: agent_1, tick: 170}
  task_32: {agent: agent_3, tick: 623}
  task_33: {agent: agent_6, tick: 668}
  task_34: {agent: agent_3, tick: 147}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 73}
  task_37: {agent: agent_0, tick: 814}
  task_38: {agent: agent_2, tick: 753}
  task_39: {agent: agent_6, tick: 78}
  task_40: {agent: agent_6, tick: 609}
  task_41: {agent: agent_7, tick: 704}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 808}
  task_44: {agent: agent_3, tick: 798}
  task_45: {agent: agent_0, tick: 602}
  task_46: {agent: agent_1, tick: 130}
  task_47: {agent: agent_9, tick: 640}
  task_48: {agent: agent_9, tick: 149}
  task_49: {agent: agent_8, tick: 511}
  task_50: {agent: agent_4, tick: 114}
  task_51: {agent: agent_8, tick: 813}
  task_52: {agent: agent_3, tick: 689}
  task_53: {agent: agent_3, tick: 103}
  task_54: {agent: agent_7, tick: 646}
  task_55: {agent: agent_8, tick: 392}
  task_56: {agent: agent_3, tick: 259}
  task_57: {agent: agent_6, tick: 569}
  task_58: {agent: agent_3, tick: 745}
  task_59: {agent: agent_6, tick: 494}
  task_60: {agent: agent_9, tick: 89}
  task_61: {agent: agent_0, tick: 338}
  task_62: {agent: agent_9, tick: 786}
  task_63: {agent: agent_7, tick: 298}
  task_64: {agent: agent_3, tick: 374}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_1, tick: 384}
  task_67: {agent: agent_7, tick: 86}
  task_68: {agent: agent_7, tick: 389}
  task_69: {agent: agent_5, tick: 502}
  task_70: {agent: agent_6, tick: 753}
  task_71: {agent: agent_0, tick: 112}
  task_72: {agent: agent_7, tick: 744}
  task_73: {agent: agent_9, tick: 491}
  task_74: {agent: agent_3, tick: 482}
  task_75: {agent: agent_3, tick: 86}
  task_76: {agent: agent_3, tick: 594}
  task_77: {agent: agent_2, tick: 815}
  task_78: {agent: agent_6, tick: 157}
  task_79: {agent: agent_8, tick: 788}
  task_80: {agent: agent_8, tick: 678}
  task_81: {agent: agent_8, tick: 131}
  task_82: {agent: agent_2, tick: 572}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_2, tick: 638}
  task_85: {agent: agent_9, tick: 294}
  task_86: {agent: agent_8, tick: 735}
  task_87: {agent: agent_7, tick: 591}
  task_88: {agent: agent_6, tick: 810}
  task_89: {agent: agent_2, tick: 708}
  task_90: {agent: agent_2, tick: 457}
  task_91: {agent: agent_4, tick: 69}
  task_92: {agent: agent_0, tick: 268}
  task_93: {agent: agent_2, tick: 329}
  task_94: {agent: agent_6, tick: 395}
  task_95: {agent: agent_8, tick: 103}
  task_96: {agent: agent_1, tick: 304}
  task_97: {agent: agent_9, tick: 384}
  task_98: {agent: agent_5, tick: 411}
  task_99: {agent: agent_8, tick: 246}
wall_time_s: 0.323429704
