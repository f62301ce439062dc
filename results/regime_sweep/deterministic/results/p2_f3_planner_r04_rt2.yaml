mission: problem_2
approach: planner
seed: 123004
makespan_ticks: 902
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 193, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 543, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 637, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 508}
  task_1: {agent: agent_7, tick: 542}
  task_2: {agent: agent_6, tick: 315}
  task_3: {agent: agent_6, tick: 475}
  task_4: {agent: agent_1, tick: 345}
  task_5: {agent: agent_3, tick: 242}
  task_6: {agent: agent_7, tick: 281}
  task_7: {agent: agent_1, tick: 707}
  task_8: {agent: agent_9, tick: 248}
  task_9: {agent: agent_7, tick: 491}
  task_10: {agent: agent_9, tick: 288}
  task_11: {agent: agent_4, tick: 269}
  task_12: {agent: agent_0, tick: 603}
  task_13: {agent: agent_9, tick: 666}
  task_14: {agent: agent_6, tick: 509}
  task_15: {agent: agent_4, tick: 575}
  task_16: {agent: agent_5, tick: 56}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_9, tick: 604}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 91}
  task_21: {agent: agent_4, tick: 213}
  task_22: {agent: agent_0, tick: 414}
  task_23: {agent: agent_7, tick: 381}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_4, tick: 430}
  task_26: {agent: agent_0, tick: 236}
  task_27: {agent: agent_4, tick: 700}
  task_28: {agent: agent_3, tick: 419}
  task_29: {agent: agent_8, tick: 420}
  task_30: {agent: agent_4, tick: 356}
  task_31: {agent: agent_9, tick: 634}
  task_32: {agent: agent_4, tick: 685}
  task_33: {agent: agent_2, tick: 621}
  task_34: {agent: agent_3, tick: 637}
  task_35: {agent: agent_4, tick: 97}
  task_36: {agent: agent_4, tick: 901}
  task_37: {agent: agent_0, tick: 134}
  task_38: {agent: agent_2, tick: 469}
  task_39: {agent: agent_2, tick: 703}
  task_40: {agent: agent_6, tick: 429}
  task_41: {agent: agent_1, tick: 678}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 631}
  task_44: {agent: agent_3, tick: 530}
  task_45: {agent: agent_0, tick: 719}
  task_46: {agent: agent_1, tick: 429}
  task_47: {agent: agent_0, tick: 88}
  task_48: {agent: agent_4, tick: 369}
  task_49: {agent: agent_4, tick: 773}
  task_50: {agent: agent_4, tick: 807}
  task_51: {agent: agent_9, tick: 505}
  task_52: {agent: agent_6, tick: 394}
  task_53: {agent: agent_3, tick: 84}
  task_54: {agent: agent_7, tick: 184}
  task_55: {agent: agent_3, tick: 320}
  task_56: {agent: agent_4, tick: 316}
  task_57: {agent: agent_2, tick: 762}
  task_58: {agent: agent_8, tick: 314}
  task_59: {agent: agent_2, tick: 558}
  task_60: {agent: agent_0, tick: 322}
  task_61: {agent: agent_9, tick: 194}
  task_62: {agent: agent_1, tick: 263}
  task_63: {agent: agent_1, tick: 199}
  task_64: {agent: agent_4, tick: 146}
  task_65: {agent: agent_2, tick: 353}
  task_66: {agent: agent_7, tick: 615}
  task_67: {agent: agent_1, tick: 296}
  task_68: {agent: agent_1, tick: 401}
  task_69: {agent: agent_8, tick: 364}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 451}
  task_72: {agent: agent_1, tick: 102}
  task_73: {agent: agent_0, tick: 193}
  task_74: {agent: agent_3, tick: 140}
  task_75: {agent: agent_3, tick: 67}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 477}
  task_78: {agent: agent_6, tick: 629}
  task_79: {agent: agent_3, tick: 352}
  task_80: {agent: agent_8, tick: 169}
  task_81: {agent: agent_8, tick: 106}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_9, tick: 114}
  task_84: {agent: agent_2, tick: 293}
  task_85: {agent: agent_0, tick: 475}
  task_86: {agent: agent_5, tick: 112}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_2, tick: 402}
  task_89: {agent: agent_6, tick: 145}
  task_90: {agent: agent_4, tick: 500}
  task_91: {agent: agent_9, tick: 391}
  task_92: {agent: agent_9, tick: 762}
  task_93: {agent: agent_6, tick: 253}
  task_94: {agent: agent_3, tick: 180}
  task_95: {agent: agent_8, tick: 459}
  task_96: {agent: agent_9, tick: 890}
  task_97: {agent: agent_1, tick: 484}
  task_98: {agent: agent_4, tick: 643}
  task_99: {agent: agent_5, tick: 171}
wall_time_s: 0.421025365
