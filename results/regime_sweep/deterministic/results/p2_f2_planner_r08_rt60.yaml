mission: problem_2
approach: planner
seed: 122008
makespan_ticks: 903
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 486, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 432}
  task_1: {agent: agent_0, tick: 568}
  task_2: {agent: agent_6, tick: 444}
  task_3: {agent: agent_2, tick: 343}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_6, tick: 354}
  task_6: {agent: agent_7, tick: 321}
  task_7: {agent: agent_0, tick: 858}
  task_8: {agent: agent_0, tick: 713}
  task_9: {agent: agent_8, tick: 813}
  task_10: {agent: agent_1, tick: 759}
  task_11: {agent: agent_4, tick: 743}
  task_12: {agent: agent_8, tick: 448}
  task_13: {agent: agent_0, tick: 462}
  task_14: {agent: agent_2, tick: 307}
  task_15: {agent: agent_5, tick: 639}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_7, tick: 421}
  task_18: {agent: agent_0, tick: 417}
  task_19: {agent: agent_5, tick: 454}
  task_20: {agent: agent_8, tick: 383}
  task_21: {agent: agent_4, tick: 648}
  task_22: {agent: agent_6, tick: 413}
  task_23: {agent: agent_1, tick: 439}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_4, tick: 436}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_2, tick: 587}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_7, tick: 881}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_3, tick: 270}
  task_35: {agent: agent_3, tick: 301}
  task_36: {agent: agent_5, tick: 894}
  task_37: {agent: agent_8, tick: 479}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_3, tick: 806}
  task_40: {agent: agent_4, tick: 479}
  task_41: {agent: agent_0, tick: 882}
  task_42: {agent: agent_5, tick: 707}
  task_43: {agent: agent_7, tick: 744}
  task_44: {agent: agent_8, tick: 596}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 255}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_0, tick: 481}
  task_49: {agent: agent_8, tick: 870}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_0, tick: 267}
  task_52: {agent: agent_8, tick: 652}
  task_53: {agent: agent_6, tick: 297}
  task_54: {agent: agent_7, tick: 791}
  task_55: {agent: agent_8, tick: 712}
  task_56: {agent: agent_4, tick: 692}
  task_57: {agent: agent_2, tick: 698}
  task_58: {agent: agent_4, tick: 327}
  task_59: {agent: agent_4, tick: 388}
  task_60: {agent: agent_0, tick: 322}
  task_61: {agent: agent_0, tick: 659}
  task_62: {agent: agent_1, tick: 654}
  task_63: {agent: agent_1, tick: 301}
  task_64: {agent: agent_5, tick: 812}
  task_65: {agent: agent_5, tick: 252}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_7, tick: 477}
  task_68: {agent: agent_1, tick: 847}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 438}
  task_71: {agent: agent_0, tick: 787}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_4, tick: 804}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_2, tick: 645}
  task_78: {agent: agent_3, tick: 886}
  task_79: {agent: agent_3, tick: 348}
  task_80: {agent: agent_5, tick: 327}
  task_81: {agent: agent_8, tick: 268}
  task_82: {agent: agent_3, tick: 596}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_2, tick: 808}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_3, tick: 727}
  task_87: {agent: agent_7, tick: 376}
  task_88: {agent: agent_5, tick: 371}
  task_89: {agent: agent_2, tick: 404}
  task_90: {agent: agent_2, tick: 902}
  task_91: {agent: agent_4, tick: 893}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_5, tick: 854}
  task_95: {agent: agent_8, tick: 302}
  task_96: {agent: agent_7, tick: 662}
  task_97: {agent: agent_1, tick: 471}
  task_98: {agent: agent_3, tick: 481}
  task_99: {agent: agent_3, tick: 694}
wall_time_s: 0.327810841
