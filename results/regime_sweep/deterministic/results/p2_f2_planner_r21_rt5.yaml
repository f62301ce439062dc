mission: problem_2
approach: planner
seed: 122021
makespan_ticks: 828
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 160, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 586, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_1, tick: 575}
  task_2: {agent: agent_4, tick: 527}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_9, tick: 720}
  task_5: {agent: agent_2, tick: 533}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_0, tick: 218}
  task_10: {agent: agent_1, tick: 661}
  task_11: {agent: agent_4, tick: 494}
  task_12: {agent: agent_4, tick: 820}
  task_13: {agent: agent_9, tick: 332}
  task_14: {agent: agent_6, tick: 305}
  task_15: {agent: agent_4, tick: 267}
  task_16: {agent: agent_8, tick: 717}
  task_17: {agent: agent_9, tick: 450}
  task_18: {agent: agent_0, tick: 573}
  task_19: {agent: agent_5, tick: 673}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_8, tick: 361}
  task_22: {agent: agent_8, tick: 466}
  task_23: {agent: agent_1, tick: 410}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_2, tick: 755}
  task_29: {agent: agent_6, tick: 366}
  task_30: {agent: agent_2, tick: 400}
  task_31: {agent: agent_8, tick: 393}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_2, tick: 643}
  task_34: {agent: agent_4, tick: 628}
  task_35: {agent: agent_5, tick: 432}
  task_36: {agent: agent_4, tick: 570}
  task_37: {agent: agent_6, tick: 724}
  task_38: {agent: agent_2, tick: 796}
  task_39: {agent: agent_6, tick: 525}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_9, tick: 193}
  task_42: {agent: agent_2, tick: 270}
  task_43: {agent: agent_7, tick: 296}
  task_44: {agent: agent_4, tick: 772}
  task_45: {agent: agent_8, tick: 825}
  task_46: {agent: agent_7, tick: 193}
  task_47: {agent: agent_6, tick: 798}
  task_48: {agent: agent_8, tick: 298}
  task_49: {agent: agent_4, tick: 348}
  task_50: {agent: agent_8, tick: 615}
  task_51: {agent: agent_0, tick: 406}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_8, tick: 492}
  task_54: {agent: agent_7, tick: 343}
  task_55: {agent: agent_5, tick: 401}
  task_56: {agent: agent_4, tick: 443}
  task_57: {agent: agent_6, tick: 692}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_5, tick: 827}
  task_60: {agent: agent_6, tick: 242}
  task_61: {agent: agent_9, tick: 816}
  task_62: {agent: agent_1, tick: 258}
  task_63: {agent: agent_7, tick: 813}
  task_64: {agent: agent_5, tick: 528}
  task_65: {agent: agent_5, tick: 223}
  task_66: {agent: agent_1, tick: 513}
  task_67: {agent: agent_7, tick: 738}
  task_68: {agent: agent_0, tick: 294}
  task_69: {agent: agent_8, tick: 246}
  task_70: {agent: agent_2, tick: 824}
  task_71: {agent: agent_9, tick: 277}
  task_72: {agent: agent_7, tick: 674}
  task_73: {agent: agent_4, tick: 729}
  task_74: {agent: agent_5, tick: 484}
  task_75: {agent: agent_8, tick: 528}
  task_76: {agent: agent_8, tick: 213}
  task_77: {agent: agent_2, tick: 705}
  task_78: {agent: agent_6, tick: 647}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 661}
  task_82: {agent: agent_2, tick: 205}
  task_83: {agent: agent_9, tick: 393}
  task_84: {agent: agent_2, tick: 334}
  task_85: {agent: agent_0, tick: 508}
  task_86: {agent: agent_8, tick: 773}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_6, tick: 429}
  task_89: {agent: agent_5, tick: 731}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 363}
  task_92: {agent: agent_4, tick: 237}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 471}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_9, tick: 543}
  task_97: {agent: agent_7, tick: 439}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_5, tick: 295}
wall_time_s: 0.39540467
