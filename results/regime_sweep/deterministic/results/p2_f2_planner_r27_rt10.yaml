mission: problem_2
approach: planner
seed: 122027
makespan_ticks: 862
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 157, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 317, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 521}
  task_1: {agent: agent_1, tick: 476}
  task_2: {agent: agent_2, tick: 860}
  task_3: {agent: agent_2, tick: 417}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_4, tick: 611}
  task_6: {agent: agent_7, tick: 616}
  task_7: {agent: agent_1, tick: 580}
  task_8: {agent: agent_9, tick: 299}
  task_9: {agent: agent_1, tick: 696}
  task_10: {agent: agent_7, tick: 710}
  task_11: {agent: agent_5, tick: 658}
  task_12: {agent: agent_0, tick: 508}
  task_13: {agent: agent_0, tick: 859}
  task_14: {agent: agent_4, tick: 313}
  task_15: {agent: agent_4, tick: 827}
  task_16: {agent: agent_8, tick: 861}
  task_17: {agent: agent_1, tick: 383}
  task_18: {agent: agent_9, tick: 633}
  task_19: {agent: agent_8, tick: 383}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_5, tick: 563}
  task_22: {agent: agent_9, tick: 569}
  task_23: {agent: agent_7, tick: 854}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_4, tick: 860}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 226}
  task_28: {agent: agent_2, tick: 480}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_2, tick: 804}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_8, tick: 241}
  task_33: {agent: agent_2, tick: 601}
  task_34: {agent: agent_4, tick: 522}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_4, tick: 554}
  task_37: {agent: agent_0, tick: 540}
  task_38: {agent: agent_6, tick: 246}
  task_39: {agent: agent_5, tick: 857}
  task_40: {agent: agent_2, tick: 636}
  task_41: {agent: agent_0, tick: 374}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 318}
  task_44: {agent: agent_5, tick: 817}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 488}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_0, tick: 829}
  task_49: {agent: agent_8, tick: 637}
  task_50: {agent: agent_8, tick: 671}
  task_51: {agent: agent_4, tick: 194}
  task_52: {agent: agent_9, tick: 469}
  task_53: {agent: agent_9, tick: 660}
  task_54: {agent: agent_7, tick: 253}
  task_55: {agent: agent_8, tick: 778}
  task_56: {agent: agent_5, tick: 607}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_5, tick: 767}
  task_60: {agent: agent_9, tick: 428}
  task_61: {agent: agent_0, tick: 740}
  task_62: {agent: agent_1, tick: 834}
  task_63: {agent: agent_1, tick: 770}
  task_64: {agent: agent_2, tick: 759}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_1, tick: 549}
  task_67: {agent: agent_0, tick: 253}
  task_68: {agent: agent_9, tick: 722}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 274}
  task_71: {agent: agent_9, tick: 850}
  task_72: {agent: agent_7, tick: 542}
  task_73: {agent: agent_0, tick: 598}
  task_74: {agent: agent_4, tick: 673}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 260}
  task_77: {agent: agent_2, tick: 537}
  task_78: {agent: agent_4, tick: 426}
  task_79: {agent: agent_8, tick: 811}
  task_80: {agent: agent_8, tick: 471}
  task_81: {agent: agent_0, tick: 408}
  task_82: {agent: agent_5, tick: 299}
  task_83: {agent: agent_0, tick: 782}
  task_84: {agent: agent_4, tick: 779}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_5, tick: 425}
  task_87: {agent: agent_1, tick: 435}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_2, tick: 370}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 791}
  task_92: {agent: agent_0, tick: 310}
  task_93: {agent: agent_2, tick: 233}
  task_94: {agent: agent_2, tick: 714}
  task_95: {agent: agent_5, tick: 385}
  task_96: {agent: agent_7, tick: 405}
  task_97: {agent: agent_1, tick: 229}
  task_98: {agent: agent_5, tick: 242}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.319811525
