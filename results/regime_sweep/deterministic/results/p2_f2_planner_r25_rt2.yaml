mission: problem_2
approach: planner
seed: 122025
makespan_ticks: 766
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 173, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 494, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 427}
  task_1: {agent: agent_7, tick: 296}
  task_2: {agent: agent_3, tick: 181}
  task_3: {agent: agent_2, tick: 242}
  task_4: {agent: agent_0, tick: 140}
  task_5: {agent: agent_6, tick: 263}
  task_6: {agent: agent_7, tick: 521}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_0, tick: 375}
  task_9: {agent: agent_1, tick: 472}
  task_10: {agent: agent_7, tick: 176}
  task_11: {agent: agent_3, tick: 396}
  task_12: {agent: agent_6, tick: 589}
  task_13: {agent: agent_9, tick: 130}
  task_14: {agent: agent_2, tick: 206}
  task_15: {agent: agent_5, tick: 325}
  task_16: {agent: agent_8, tick: 275}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_9, tick: 342}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 691}
  task_21: {agent: agent_3, tick: 289}
  task_22: {agent: agent_6, tick: 323}
  task_23: {agent: agent_5, tick: 137}
  task_24: {agent: agent_7, tick: 431}
  task_25: {agent: agent_2, tick: 369}
  task_26: {agent: agent_0, tick: 601}
  task_27: {agent: agent_5, tick: 283}
  task_28: {agent: agent_6, tick: 765}
  task_29: {agent: agent_0, tick: 485}
  task_30: {agent: agent_5, tick: 236}
  task_31: {agent: agent_1, tick: 170}
  task_32: {agent: agent_8, tick: 510}
  task_33: {agent: agent_6, tick: 654}
  task_34: {agent: agent_3, tick: 147}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 73}
  task_37: {agent: agent_0, tick: 722}
  task_38: {agent: agent_2, tick: 690}
  task_39: {agent: agent_6, tick: 78}
  task_40: {agent: agent_2, tick: 741}
  task_41: {agent: agent_7, tick: 577}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_9, tick: 560}
  task_44: {agent: agent_8, tick: 745}
  task_45: {agent: agent_9, tick: 614}
  task_46: {agent: agent_1, tick: 130}
  task_47: {agent: agent_0, tick: 676}
  task_48: {agent: agent_9, tick: 149}
  task_49: {agent: agent_8, tick: 473}
  task_50: {agent: agent_4, tick: 114}
  task_51: {agent: agent_0, tick: 759}
  task_52: {agent: agent_0, tick: 544}
  task_53: {agent: agent_3, tick: 103}
  task_54: {agent: agent_1, tick: 631}
  task_55: {agent: agent_8, tick: 353}
  task_56: {agent: agent_3, tick: 234}
  task_57: {agent: agent_6, tick: 533}
  task_58: {agent: agent_8, tick: 692}
  task_59: {agent: agent_6, tick: 476}
  task_60: {agent: agent_9, tick: 89}
  task_61: {agent: agent_0, tick: 320}
  task_62: {agent: agent_9, tick: 750}
  task_63: {agent: agent_7, tick: 245}
  task_64: {agent: agent_3, tick: 349}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_1, tick: 366}
  task_67: {agent: agent_7, tick: 86}
  task_68: {agent: agent_7, tick: 337}
  task_69: {agent: agent_5, tick: 484}
  task_70: {agent: agent_3, tick: 639}
  task_71: {agent: agent_0, tick: 112}
  task_72: {agent: agent_7, tick: 618}
  task_73: {agent: agent_9, tick: 473}
  task_74: {agent: agent_3, tick: 457}
  task_75: {agent: agent_3, tick: 86}
  task_76: {agent: agent_3, tick: 579}
  task_77: {agent: agent_6, tick: 715}
  task_78: {agent: agent_6, tick: 157}
  task_79: {agent: agent_3, tick: 513}
  task_80: {agent: agent_3, tick: 763}
  task_81: {agent: agent_8, tick: 131}
  task_82: {agent: agent_2, tick: 510}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_2, tick: 576}
  task_85: {agent: agent_9, tick: 276}
  task_86: {agent: agent_8, tick: 595}
  task_87: {agent: agent_1, tick: 577}
  task_88: {agent: agent_3, tick: 696}
  task_89: {agent: agent_2, tick: 645}
  task_90: {agent: agent_2, tick: 439}
  task_91: {agent: agent_4, tick: 69}
  task_92: {agent: agent_0, tick: 250}
  task_93: {agent: agent_2, tick: 311}
  task_94: {agent: agent_6, tick: 377}
  task_95: {agent: agent_8, tick: 103}
  task_96: {agent: agent_1, tick: 286}
  task_97: {agent: agent_9, tick: 366}
  task_98: {agent: agent_5, tick: 393}
  task_99: {agent: agent_8, tick: 208}
wall_time_s: 0.322974229
