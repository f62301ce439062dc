mission: problem_2
approach: planner
seed: 122008
makespan_ticks: 793
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 431, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 377}
  task_1: {agent: agent_0, tick: 458}
  task_2: {agent: agent_6, tick: 389}
  task_3: {agent: agent_2, tick: 288}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_6, tick: 299}
  task_6: {agent: agent_7, tick: 266}
  task_7: {agent: agent_0, tick: 748}
  task_8: {agent: agent_0, tick: 603}
  task_9: {agent: agent_8, tick: 703}
  task_10: {agent: agent_1, tick: 649}
  task_11: {agent: agent_4, tick: 633}
  task_12: {agent: agent_8, tick: 393}
  task_13: {agent: agent_0, tick: 407}
  task_14: {agent: agent_2, tick: 252}
  task_15: {agent: agent_5, tick: 529}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_7, tick: 366}
  task_18: {agent: agent_0, tick: 362}
  task_19: {agent: agent_5, tick: 399}
  task_20: {agent: agent_8, tick: 328}
  task_21: {agent: agent_4, tick: 538}
  task_22: {agent: agent_6, tick: 358}
  task_23: {agent: agent_1, tick: 384}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_4, tick: 381}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_2, tick: 477}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_7, tick: 771}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_3, tick: 215}
  task_35: {agent: agent_3, tick: 246}
  task_36: {agent: agent_5, tick: 784}
  task_37: {agent: agent_8, tick: 424}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_3, tick: 696}
  task_40: {agent: agent_4, tick: 424}
  task_41: {agent: agent_0, tick: 772}
  task_42: {agent: agent_5, tick: 597}
  task_43: {agent: agent_7, tick: 634}
  task_44: {agent: agent_8, tick: 486}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 200}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_0, tick: 426}
  task_49: {agent: agent_8, tick: 760}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_0, tick: 212}
  task_52: {agent: agent_8, tick: 542}
  task_53: {agent: agent_6, tick: 242}
  task_54: {agent: agent_7, tick: 681}
  task_55: {agent: agent_8, tick: 602}
  task_56: {agent: agent_4, tick: 582}
  task_57: {agent: agent_2, tick: 588}
  task_58: {agent: agent_4, tick: 272}
  task_59: {agent: agent_4, tick: 333}
  task_60: {agent: agent_0, tick: 267}
  task_61: {agent: agent_0, tick: 549}
  task_62: {agent: agent_1, tick: 544}
  task_63: {agent: agent_1, tick: 246}
  task_64: {agent: agent_5, tick: 702}
  task_65: {agent: agent_5, tick: 197}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_7, tick: 422}
  task_68: {agent: agent_1, tick: 737}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 383}
  task_71: {agent: agent_0, tick: 677}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_4, tick: 694}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_2, tick: 535}
  task_78: {agent: agent_3, tick: 776}
  task_79: {agent: agent_3, tick: 293}
  task_80: {agent: agent_5, tick: 272}
  task_81: {agent: agent_8, tick: 213}
  task_82: {agent: agent_3, tick: 486}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_2, tick: 698}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_3, tick: 617}
  task_87: {agent: agent_7, tick: 321}
  task_88: {agent: agent_5, tick: 316}
  task_89: {agent: agent_2, tick: 349}
  task_90: {agent: agent_2, tick: 792}
  task_91: {agent: agent_4, tick: 783}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_5, tick: 744}
  task_95: {agent: agent_8, tick: 247}
  task_96: {agent: agent_7, tick: 552}
  task_97: {agent: agent_1, tick: 416}
  task_98: {agent: agent_3, tick: 426}
  task_99: {agent: agent_3, tick: 584}
wall_time_s: 0.383209297
