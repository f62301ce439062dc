mission: problem_2
approach: adaptive
seed: 122025
makespan_ticks: 883
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 173, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_5, tick: 577, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 723}
  task_1: {agent: agent_7, tick: 381}
  task_2: {agent: agent_3, tick: 181}
  task_3: {agent: agent_6, tick: 782}
  task_4: {agent: agent_0, tick: 140}
  task_5: {agent: agent_5, tick: 192}
  task_6: {agent: agent_0, tick: 562}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_6, tick: 393}
  task_9: {agent: agent_7, tick: 225}
  task_10: {agent: agent_7, tick: 176}
  task_11: {agent: agent_3, tick: 285}
  task_12: {agent: agent_0, tick: 404}
  task_13: {agent: agent_9, tick: 130}
  task_14: {agent: agent_2, tick: 491}
  task_15: {agent: agent_8, tick: 828}
  task_16: {agent: agent_3, tick: 488}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_9, tick: 465}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_0, tick: 273}
  task_21: {agent: agent_5, tick: 272}
  task_22: {agent: agent_9, tick: 523}
  task_23: {agent: agent_5, tick: 137}
  task_24: {agent: agent_1, tick: 262}
  task_25: {agent: agent_5, tick: 541}
  task_26: {agent: agent_9, tick: 343}
  task_27: {agent: agent_5, tick: 489}
  task_28: {agent: agent_2, tick: 549}
  task_29: {agent: agent_0, tick: 205}
  task_30: {agent: agent_5, tick: 301}
  task_31: {agent: agent_1, tick: 170}
  task_32: {agent: agent_5, tick: 503}
  task_33: {agent: agent_2, tick: 386}
  task_34: {agent: agent_3, tick: 147}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 73}
  task_37: {agent: agent_9, tick: 303}
  task_38: {agent: agent_6, tick: 738}
  task_39: {agent: agent_6, tick: 78}
  task_40: {agent: agent_2, tick: 327}
  task_41: {agent: agent_1, tick: 585}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 484}
  task_44: {agent: agent_8, tick: 286}
  task_45: {agent: agent_8, tick: 587}
  task_46: {agent: agent_1, tick: 130}
  task_47: {agent: agent_0, tick: 354}
  task_48: {agent: agent_9, tick: 149}
  task_49: {agent: agent_5, tick: 386}
  task_50: {agent: agent_4, tick: 114}
  task_51: {agent: agent_6, tick: 814}
  task_52: {agent: agent_8, tick: 460}
  task_53: {agent: agent_3, tick: 103}
  task_54: {agent: agent_1, tick: 386}
  task_55: {agent: agent_8, tick: 430}
  task_56: {agent: agent_3, tick: 234}
  task_57: {agent: agent_2, tick: 229}
  task_58: {agent: agent_8, tick: 366}
  task_59: {agent: agent_2, tick: 293}
  task_60: {agent: agent_9, tick: 89}
  task_61: {agent: agent_6, tick: 445}
  task_62: {agent: agent_1, tick: 556}
  task_63: {agent: agent_8, tick: 882}
  task_64: {agent: agent_3, tick: 332}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_1, tick: 512}
  task_67: {agent: agent_7, tick: 86}
  task_68: {agent: agent_9, tick: 201}
  task_69: {agent: agent_3, tick: 521}
  task_70: {agent: agent_2, tick: 573}
  task_71: {agent: agent_0, tick: 112}
  task_72: {agent: agent_9, tick: 252}
  task_73: {agent: agent_0, tick: 471}
  task_74: {agent: agent_3, tick: 386}
  task_75: {agent: agent_3, tick: 86}
  task_76: {agent: agent_3, tick: 581}
  task_77: {agent: agent_2, tick: 448}
  task_78: {agent: agent_6, tick: 157}
  task_79: {agent: agent_3, tick: 437}
  task_80: {agent: agent_8, tick: 672}
  task_81: {agent: agent_8, tick: 131}
  task_82: {agent: agent_6, tick: 558}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_6, tick: 624}
  task_85: {agent: agent_9, tick: 584}
  task_86: {agent: agent_8, tick: 535}
  task_87: {agent: agent_1, tick: 461}
  task_88: {agent: agent_2, tick: 630}
  task_89: {agent: agent_6, tick: 694}
  task_90: {agent: agent_5, tick: 464}
  task_91: {agent: agent_4, tick: 69}
  task_92: {agent: agent_6, tick: 504}
  task_93: {agent: agent_6, tick: 304}
  task_94: {agent: agent_6, tick: 250}
  task_95: {agent: agent_8, tick: 103}
  task_96: {agent: agent_1, tick: 344}
  task_97: {agent: agent_7, tick: 320}
  task_98: {agent: agent_8, tick: 772}
  task_99: {agent: agent_8, tick: 208}
wall_time_s: 0.18819231
