mission: problem_2
approach: planner
seed: 123002
makespan_ticks: 890
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 408, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 650, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 889}
  task_1: {agent: agent_1, tick: 232}
  task_2: {agent: agent_5, tick: 877}
  task_3: {agent: agent_5, tick: 331}
  task_4: {agent: agent_7, tick: 587}
  task_5: {agent: agent_2, tick: 732}
  task_6: {agent: agent_7, tick: 567}
  task_7: {agent: agent_0, tick: 845}
  task_8: {agent: agent_0, tick: 244}
  task_9: {agent: agent_7, tick: 332}
  task_10: {agent: agent_1, tick: 315}
  task_11: {agent: agent_3, tick: 774}
  task_12: {agent: agent_0, tick: 609}
  task_13: {agent: agent_4, tick: 312}
  task_14: {agent: agent_6, tick: 340}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_8, tick: 258}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_3, tick: 845}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 307}
  task_21: {agent: agent_5, tick: 834}
  task_22: {agent: agent_8, tick: 479}
  task_23: {agent: agent_8, tick: 542}
  task_24: {agent: agent_7, tick: 868}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_2, tick: 477}
  task_29: {agent: agent_0, tick: 762}
  task_30: {agent: agent_5, tick: 610}
  task_31: {agent: agent_1, tick: 402}
  task_32: {agent: agent_5, tick: 556}
  task_33: {agent: agent_6, tick: 614}
  task_34: {agent: agent_8, tick: 608}
  task_35: {agent: agent_4, tick: 479}
  task_36: {agent: agent_8, tick: 640}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_3, tick: 307}
  task_39: {agent: agent_2, tick: 351}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_7, tick: 631}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 746}
  task_44: {agent: agent_3, tick: 232}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_7, tick: 247}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 331}
  task_49: {agent: agent_4, tick: 753}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_8, tick: 294}
  task_52: {agent: agent_6, tick: 546}
  task_53: {agent: agent_8, tick: 563}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 275}
  task_56: {agent: agent_5, tick: 703}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_6, tick: 506}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_0, tick: 807}
  task_63: {agent: agent_0, tick: 310}
  task_64: {agent: agent_4, tick: 281}
  task_65: {agent: agent_5, tick: 453}
  task_66: {agent: agent_7, tick: 463}
  task_67: {agent: agent_0, tick: 392}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_5, tick: 361}
  task_70: {agent: agent_2, tick: 566}
  task_71: {agent: agent_0, tick: 504}
  task_72: {agent: agent_7, tick: 493}
  task_73: {agent: agent_6, tick: 770}
  task_74: {agent: agent_4, tick: 573}
  task_75: {agent: agent_4, tick: 517}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 535}
  task_78: {agent: agent_2, tick: 298}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_3, tick: 498}
  task_81: {agent: agent_3, tick: 518}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_3, tick: 576}
  task_84: {agent: agent_5, tick: 537}
  task_85: {agent: agent_6, tick: 886}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_2, tick: 867}
  task_89: {agent: agent_3, tick: 364}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_4, tick: 404}
  task_92: {agent: agent_0, tick: 354}
  task_93: {agent: agent_4, tick: 625}
  task_94: {agent: agent_5, tick: 763}
  task_95: {agent: agent_3, tick: 405}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_8, tick: 357}
  task_98: {agent: agent_4, tick: 855}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.384708406
