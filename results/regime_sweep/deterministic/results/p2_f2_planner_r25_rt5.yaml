mission: problem_2
approach: planner
seed: 122025
makespan_ticks: 786
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 173, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 497, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 430}
  task_1: {agent: agent_7, tick: 334}
  task_2: {agent: agent_3, tick: 191}
  task_3: {agent: agent_2, tick: 245}
  task_4: {agent: agent_0, tick: 140}
  task_5: {agent: agent_6, tick: 266}
  task_6: {agent: agent_0, tick: 675}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_0, tick: 378}
  task_9: {agent: agent_1, tick: 475}
  task_10: {agent: agent_7, tick: 213}
  task_11: {agent: agent_3, tick: 406}
  task_12: {agent: agent_9, tick: 546}
  task_13: {agent: agent_9, tick: 130}
  task_14: {agent: agent_2, tick: 209}
  task_15: {agent: agent_5, tick: 328}
  task_16: {agent: agent_8, tick: 298}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_9, tick: 345}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 697}
  task_21: {agent: agent_3, tick: 299}
  task_22: {agent: agent_6, tick: 326}
  task_23: {agent: agent_5, tick: 137}
  task_24: {agent: agent_7, tick: 468}
  task_25: {agent: agent_2, tick: 372}
  task_26: {agent: agent_0, tick: 756}
  task_27: {agent: agent_5, tick: 286}
  task_28: {agent: agent_6, tick: 700}
  task_29: {agent: agent_0, tick: 488}
  task_30: {agent: agent_5, tick: 239}
  task_31: {agent: agent_1, tick: 170}
  task_32: {agent: agent_3, tick: 593}
  task_33: {agent: agent_6, tick: 638}
  task_34: {agent: agent_3, tick: 147}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 73}
  task_37: {agent: agent_0, tick: 784}
  task_38: {agent: agent_2, tick: 723}
  task_39: {agent: agent_6, tick: 78}
  task_40: {agent: agent_6, tick: 579}
  task_41: {agent: agent_7, tick: 674}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 778}
  task_44: {agent: agent_3, tick: 768}
  task_45: {agent: agent_0, tick: 572}
  task_46: {agent: agent_1, tick: 130}
  task_47: {agent: agent_9, tick: 610}
  task_48: {agent: agent_9, tick: 149}
  task_49: {agent: agent_8, tick: 496}
  task_50: {agent: agent_4, tick: 114}
  task_51: {agent: agent_8, tick: 783}
  task_52: {agent: agent_3, tick: 659}
  task_53: {agent: agent_3, tick: 103}
  task_54: {agent: agent_7, tick: 616}
  task_55: {agent: agent_8, tick: 377}
  task_56: {agent: agent_3, tick: 244}
  task_57: {agent: agent_6, tick: 539}
  task_58: {agent: agent_3, tick: 715}
  task_59: {agent: agent_6, tick: 479}
  task_60: {agent: agent_9, tick: 89}
  task_61: {agent: agent_0, tick: 323}
  task_62: {agent: agent_9, tick: 756}
  task_63: {agent: agent_7, tick: 283}
  task_64: {agent: agent_3, tick: 359}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_1, tick: 369}
  task_67: {agent: agent_7, tick: 86}
  task_68: {agent: agent_7, tick: 374}
  task_69: {agent: agent_5, tick: 487}
  task_70: {agent: agent_6, tick: 723}
  task_71: {agent: agent_0, tick: 112}
  task_72: {agent: agent_7, tick: 714}
  task_73: {agent: agent_9, tick: 476}
  task_74: {agent: agent_3, tick: 467}
  task_75: {agent: agent_3, tick: 86}
  task_76: {agent: agent_3, tick: 564}
  task_77: {agent: agent_2, tick: 785}
  task_78: {agent: agent_6, tick: 157}
  task_79: {agent: agent_8, tick: 758}
  task_80: {agent: agent_8, tick: 648}
  task_81: {agent: agent_8, tick: 131}
  task_82: {agent: agent_2, tick: 542}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_2, tick: 608}
  task_85: {agent: agent_9, tick: 279}
  task_86: {agent: agent_8, tick: 705}
  task_87: {agent: agent_7, tick: 561}
  task_88: {agent: agent_6, tick: 780}
  task_89: {agent: agent_2, tick: 678}
  task_90: {agent: agent_2, tick: 442}
  task_91: {agent: agent_4, tick: 69}
  task_92: {agent: agent_0, tick: 253}
  task_93: {agent: agent_2, tick: 314}
  task_94: {agent: agent_6, tick: 380}
  task_95: {agent: agent_8, tick: 103}
  task_96: {agent: agent_1, tick: 289}
  task_97: {agent: agent_9, tick: 369}
  task_98: {agent: agent_5, tick: 396}
  task_99: {agent: agent_8, tick: 231}
wall_time_s: 0.331910432
