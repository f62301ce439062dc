mission: problem_2
approach: planner
seed: 123001
makespan_ticks: 1140
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 239, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 505, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 780, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 143}
  task_1: {agent: agent_1, tick: 642}
  task_2: {agent: agent_6, tick: 726}
  task_3: {agent: agent_3, tick: 38}
  task_4: {agent: agent_7, tick: 912}
  task_5: {agent: agent_5, tick: 1036}
  task_6: {agent: agent_7, tick: 973}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_0, tick: 143}
  task_9: {agent: agent_7, tick: 225}
  task_10: {agent: agent_1, tick: 726}
  task_11: {agent: agent_5, tick: 969}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_8, tick: 954}
  task_14: {agent: agent_6, tick: 1123}
  task_15: {agent: agent_8, tick: 417}
  task_16: {agent: agent_4, tick: 162}
  task_17: {agent: agent_1, tick: 390}
  task_18: {agent: agent_8, tick: 1041}
  task_19: {agent: agent_8, tick: 131}
  task_20: {agent: agent_6, tick: 139}
  task_21: {agent: agent_3, tick: 1072}
  task_22: {agent: agent_4, tick: 1078}
  task_23: {agent: agent_1, tick: 992}
  task_24: {agent: agent_9, tick: 135}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_6, tick: 1032}
  task_27: {agent: agent_8, tick: 472}
  task_28: {agent: agent_6, tick: 227}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_6, tick: 895}
  task_31: {agent: agent_9, tick: 202}
  task_32: {agent: agent_8, tick: 487}
  task_33: {agent: agent_4, tick: 108}
  task_34: {agent: agent_5, tick: 1079}
  task_35: {agent: agent_8, tick: 1139}
  task_36: {agent: agent_5, tick: 919}
  task_37: {agent: agent_6, tick: 991}
  task_38: {agent: agent_6, tick: 175}
  task_39: {agent: agent_6, tick: 449}
  task_40: {agent: agent_6, tick: 1075}
  task_41: {agent: agent_0, tick: 391}
  task_42: {agent: agent_3, tick: 708}
  task_43: {agent: agent_1, tick: 466}
  task_44: {agent: agent_5, tick: 191}
  task_45: {agent: agent_0, tick: 653}
  task_46: {agent: agent_7, tick: 688}
  task_47: {agent: agent_0, tick: 732}
  task_48: {agent: agent_8, tick: 746}
  task_49: {agent: agent_5, tick: 680}
  task_50: {agent: agent_8, tick: 642}
  task_51: {agent: agent_9, tick: 367}
  task_52: {agent: agent_9, tick: 394}
  task_53: {agent: agent_9, tick: 167}
  task_54: {agent: agent_7, tick: 763}
  task_55: {agent: agent_5, tick: 122}
  task_56: {agent: agent_8, tick: 924}
  task_57: {agent: agent_6, tick: 649}
  task_58: {agent: agent_5, tick: 58}
  task_59: {agent: agent_4, tick: 772}
  task_60: {agent: agent_3, tick: 949}
  task_61: {agent: agent_0, tick: 195}
  task_62: {agent: agent_7, tick: 118}
  task_63: {agent: agent_1, tick: 166}
  task_64: {agent: agent_3, tick: 1006}
  task_65: {agent: agent_4, tick: 437}
  task_66: {agent: agent_7, tick: 73}
  task_67: {agent: agent_7, tick: 1042}
  task_68: {agent: agent_7, tick: 426}
  task_69: {agent: agent_8, tick: 169}
  task_70: {agent: agent_5, tick: 391}
  task_71: {agent: agent_3, tick: 772}
  task_72: {agent: agent_0, tick: 431}
  task_73: {agent: agent_9, tick: 464}
  task_74: {agent: agent_5, tick: 1138}
  task_75: {agent: agent_8, tick: 1115}
  task_76: {agent: agent_8, tick: 229}
  task_77: {agent: agent_6, tick: 388}
  task_78: {agent: agent_4, tick: 965}
  task_79: {agent: agent_4, tick: 42}
  task_80: {agent: agent_3, tick: 488}
  task_81: {agent: agent_3, tick: 174}
  task_82: {agent: agent_4, tick: 645}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_5, tick: 490}
  task_85: {agent: agent_4, tick: 1139}
  task_86: {agent: agent_3, tick: 370}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_3, tick: 421}
  task_89: {agent: agent_4, tick: 222}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_8, tick: 726}
  task_92: {agent: agent_8, tick: 454}
  task_93: {agent: agent_2, tick: 161}
  task_94: {agent: agent_3, tick: 1135}
  task_95: {agent: agent_3, tick: 94}
  task_96: {agent: agent_5, tick: 231}
  task_97: {agent: agent_8, tick: 1066}
  task_98: {agent: agent_8, tick: 55}
  task_99: {agent: agent_4, tick: 393}
wall_time_s: 0.393298562
