mission: problem_2
approach: planner
seed: 122021
makespan_ticks: 858
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 160, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 601, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_1, tick: 590}
  task_2: {agent: agent_4, tick: 542}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_9, tick: 750}
  task_5: {agent: agent_2, tick: 548}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_0, tick: 233}
  task_10: {agent: agent_1, tick: 691}
  task_11: {agent: agent_4, tick: 509}
  task_12: {agent: agent_4, tick: 850}
  task_13: {agent: agent_9, tick: 347}
  task_14: {agent: agent_6, tick: 320}
  task_15: {agent: agent_4, tick: 282}
  task_16: {agent: agent_8, tick: 747}
  task_17: {agent: agent_9, tick: 465}
  task_18: {agent: agent_0, tick: 588}
  task_19: {agent: agent_5, tick: 703}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_8, tick: 376}
  task_22: {agent: agent_8, tick: 481}
  task_23: {agent: agent_1, tick: 425}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_2, tick: 785}
  task_29: {agent: agent_6, tick: 381}
  task_30: {agent: agent_2, tick: 415}
  task_31: {agent: agent_8, tick: 408}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_2, tick: 673}
  task_34: {agent: agent_4, tick: 658}
  task_35: {agent: agent_5, tick: 447}
  task_36: {agent: agent_4, tick: 585}
  task_37: {agent: agent_6, tick: 754}
  task_38: {agent: agent_2, tick: 826}
  task_39: {agent: agent_6, tick: 540}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_9, tick: 208}
  task_42: {agent: agent_2, tick: 285}
  task_43: {agent: agent_7, tick: 311}
  task_44: {agent: agent_4, tick: 802}
  task_45: {agent: agent_8, tick: 855}
  task_46: {agent: agent_7, tick: 208}
  task_47: {agent: agent_6, tick: 828}
  task_48: {agent: agent_8, tick: 313}
  task_49: {agent: agent_4, tick: 363}
  task_50: {agent: agent_8, tick: 645}
  task_51: {agent: agent_0, tick: 421}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_8, tick: 507}
  task_54: {agent: agent_7, tick: 358}
  task_55: {agent: agent_5, tick: 416}
  task_56: {agent: agent_4, tick: 458}
  task_57: {agent: agent_6, tick: 722}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_5, tick: 857}
  task_60: {agent: agent_6, tick: 257}
  task_61: {agent: agent_9, tick: 846}
  task_62: {agent: agent_1, tick: 273}
  task_63: {agent: agent_7, tick: 843}
  task_64: {agent: agent_5, tick: 543}
  task_65: {agent: agent_5, tick: 238}
  task_66: {agent: agent_1, tick: 528}
  task_67: {agent: agent_7, tick: 768}
  task_68: {agent: agent_0, tick: 309}
  task_69: {agent: agent_8, tick: 261}
  task_70: {agent: agent_2, tick: 854}
  task_71: {agent: agent_9, tick: 292}
  task_72: {agent: agent_7, tick: 704}
  task_73: {agent: agent_4, tick: 759}
  task_74: {agent: agent_5, tick: 499}
  task_75: {agent: agent_8, tick: 543}
  task_76: {agent: agent_8, tick: 228}
  task_77: {agent: agent_2, tick: 735}
  task_78: {agent: agent_6, tick: 677}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 691}
  task_82: {agent: agent_2, tick: 220}
  task_83: {agent: agent_9, tick: 408}
  task_84: {agent: agent_2, tick: 349}
  task_85: {agent: agent_0, tick: 523}
  task_86: {agent: agent_8, tick: 803}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_6, tick: 444}
  task_89: {agent: agent_5, tick: 761}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 378}
  task_92: {agent: agent_4, tick: 252}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 486}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_9, tick: 558}
  task_97: {agent: agent_7, tick: 454}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_5, tick: 310}
wall_time_s: 0.323595028
