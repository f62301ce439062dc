mission: problem_2
approach: planner
seed: 122022
makespan_ticks: 780
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 186, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 492, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 373}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_6, tick: 411}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_4, tick: 779}
  task_6: {agent: agent_7, tick: 459}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 354}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 461}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_8, tick: 232}
  task_14: {agent: agent_2, tick: 409}
  task_15: {agent: agent_8, tick: 695}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_0, tick: 569}
  task_18: {agent: agent_6, tick: 384}
  task_19: {agent: agent_3, tick: 584}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_4, tick: 597}
  task_22: {agent: agent_4, tick: 721}
  task_23: {agent: agent_9, tick: 221}
  task_24: {agent: agent_1, tick: 614}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_4, tick: 345}
  task_27: {agent: agent_3, tick: 302}
  task_28: {agent: agent_2, tick: 580}
  task_29: {agent: agent_3, tick: 395}
  task_30: {agent: agent_4, tick: 539}
  task_31: {agent: agent_1, tick: 668}
  task_32: {agent: agent_3, tick: 316}
  task_33: {agent: agent_2, tick: 258}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 773}
  task_37: {agent: agent_6, tick: 226}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_2, tick: 645}
  task_40: {agent: agent_2, tick: 361}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_3, tick: 716}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 297}
  task_45: {agent: agent_6, tick: 758}
  task_46: {agent: agent_1, tick: 361}
  task_47: {agent: agent_6, tick: 680}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_8, tick: 775}
  task_50: {agent: agent_5, tick: 538}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_6, tick: 312}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_4, tick: 641}
  task_57: {agent: agent_6, tick: 263}
  task_58: {agent: agent_8, tick: 585}
  task_59: {agent: agent_2, tick: 328}
  task_60: {agent: agent_4, tick: 432}
  task_61: {agent: agent_0, tick: 406}
  task_62: {agent: agent_7, tick: 223}
  task_63: {agent: agent_7, tick: 311}
  task_64: {agent: agent_5, tick: 648}
  task_65: {agent: agent_5, tick: 377}
  task_66: {agent: agent_9, tick: 596}
  task_67: {agent: agent_7, tick: 358}
  task_68: {agent: agent_7, tick: 629}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_3, tick: 285}
  task_72: {agent: agent_8, tick: 304}
  task_73: {agent: agent_6, tick: 599}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_5, tick: 730}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_4, tick: 244}
  task_78: {agent: agent_2, tick: 724}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_5, tick: 332}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_3, tick: 651}
  task_83: {agent: agent_8, tick: 652}
  task_84: {agent: agent_5, tick: 461}
  task_85: {agent: agent_6, tick: 477}
  task_86: {agent: agent_3, tick: 504}
  task_87: {agent: agent_7, tick: 571}
  task_88: {agent: agent_3, tick: 458}
  task_89: {agent: agent_2, tick: 465}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 263}
  task_92: {agent: agent_3, tick: 760}
  task_93: {agent: agent_5, tick: 583}
  task_94: {agent: agent_5, tick: 690}
  task_95: {agent: agent_8, tick: 415}
  task_96: {agent: agent_1, tick: 277}
  task_97: {agent: agent_7, tick: 691}
  task_98: {agent: agent_5, tick: 244}
  task_99: {agent: agent_8, tick: 478}
wall_time_s: 0.383250623
