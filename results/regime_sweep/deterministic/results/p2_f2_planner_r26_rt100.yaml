mission: problem_2
approach: planner
seed: 122026
makespan_ticks: 1099
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_4, tick: 617, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 745}
  task_1: {agent: agent_7, tick: 303}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_5, tick: 370}
  task_4: {agent: agent_7, tick: 515}
  task_5: {agent: agent_6, tick: 845}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_7, tick: 795}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 571}
  task_10: {agent: agent_0, tick: 840}
  task_11: {agent: agent_3, tick: 835}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_9, tick: 395}
  task_14: {agent: agent_5, tick: 404}
  task_15: {agent: agent_5, tick: 1018}
  task_16: {agent: agent_5, tick: 447}
  task_17: {agent: agent_1, tick: 483}
  task_18: {agent: agent_0, tick: 597}
  task_19: {agent: agent_5, tick: 569}
  task_20: {agent: agent_0, tick: 439}
  task_21: {agent: agent_3, tick: 363}
  task_22: {agent: agent_6, tick: 787}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_1, tick: 394}
  task_25: {agent: agent_6, tick: 404}
  task_26: {agent: agent_0, tick: 350}
  task_27: {agent: agent_3, tick: 976}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_3, tick: 305}
  task_31: {agent: agent_0, tick: 524}
  task_32: {agent: agent_3, tick: 991}
  task_33: {agent: agent_2, tick: 386}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_3, tick: 420}
  task_37: {agent: agent_0, tick: 309}
  task_38: {agent: agent_5, tick: 488}
  task_39: {agent: agent_2, tick: 446}
  task_40: {agent: agent_6, tick: 1030}
  task_41: {agent: agent_1, tick: 840}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_1, tick: 800}
  task_44: {agent: agent_3, tick: 515}
  task_45: {agent: agent_0, tick: 994}
  task_46: {agent: agent_9, tick: 435}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_6, tick: 513}
  task_49: {agent: agent_5, tick: 1098}
  task_50: {agent: agent_3, tick: 955}
  task_51: {agent: agent_9, tick: 463}
  task_52: {agent: agent_9, tick: 490}
  task_53: {agent: agent_6, tick: 864}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_3, tick: 764}
  task_56: {agent: agent_3, tick: 882}
  task_57: {agent: agent_2, tick: 570}
  task_58: {agent: agent_3, tick: 1095}
  task_59: {agent: agent_2, tick: 855}
  task_60: {agent: agent_6, tick: 582}
  task_61: {agent: agent_6, tick: 465}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_9, tick: 324}
  task_64: {agent: agent_2, tick: 754}
  task_65: {agent: agent_5, tick: 608}
  task_66: {agent: agent_7, tick: 565}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_7, tick: 344}
  task_69: {agent: agent_5, tick: 327}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_9, tick: 759}
  task_73: {agent: agent_9, tick: 560}
  task_74: {agent: agent_4, tick: 327}
  task_75: {agent: agent_4, tick: 367}
  task_76: {agent: agent_4, tick: 450}
  task_77: {agent: agent_6, tick: 1098}
  task_78: {agent: agent_2, tick: 526}
  task_79: {agent: agent_3, tick: 568}
  task_80: {agent: agent_4, tick: 609}
  task_81: {agent: agent_0, tick: 1035}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_0, tick: 891}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_9, tick: 912}
  task_86: {agent: agent_5, tick: 828}
  task_87: {agent: agent_7, tick: 876}
  task_88: {agent: agent_4, tick: 542}
  task_89: {agent: agent_6, tick: 971}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 932}
  task_95: {agent: agent_5, tick: 787}
  task_96: {agent: agent_7, tick: 446}
  task_97: {agent: agent_9, tick: 850}
  task_98: {agent: agent_5, tick: 962}
  task_99: {agent: agent_5, tick: 886}
wall_time_s: 0.294109726
