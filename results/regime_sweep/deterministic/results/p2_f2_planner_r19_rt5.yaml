mission: problem_2
approach: planner
seed: 122019
makespan_ticks: 704
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 371, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 524, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 121}
  task_1: {agent: agent_0, tick: 100}
  task_2: {agent: agent_6, tick: 330}
  task_3: {agent: agent_6, tick: 127}
  task_4: {agent: agent_1, tick: 524}
  task_5: {agent: agent_2, tick: 331}
  task_6: {agent: agent_7, tick: 473}
  task_7: {agent: agent_0, tick: 25}
  task_8: {agent: agent_3, tick: 482}
  task_9: {agent: agent_1, tick: 466}
  task_10: {agent: agent_0, tick: 368}
  task_11: {agent: agent_3, tick: 661}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_9, tick: 489}
  task_14: {agent: agent_5, tick: 688}
  task_15: {agent: agent_8, tick: 271}
  task_16: {agent: agent_8, tick: 119}
  task_17: {agent: agent_1, tick: 567}
  task_18: {agent: agent_8, tick: 644}
  task_19: {agent: agent_8, tick: 206}
  task_20: {agent: agent_9, tick: 356}
  task_21: {agent: agent_8, tick: 453}
  task_22: {agent: agent_6, tick: 243}
  task_23: {agent: agent_7, tick: 293}
  task_24: {agent: agent_1, tick: 131}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_9, tick: 169}
  task_27: {agent: agent_8, tick: 352}
  task_28: {agent: agent_3, tick: 241}
  task_29: {agent: agent_0, tick: 571}
  task_30: {agent: agent_2, tick: 196}
  task_31: {agent: agent_9, tick: 683}
  task_32: {agent: agent_5, tick: 50}
  task_33: {agent: agent_2, tick: 580}
  task_34: {agent: agent_8, tick: 578}
  task_35: {agent: agent_8, tick: 683}
  task_36: {agent: agent_3, tick: 699}
  task_37: {agent: agent_9, tick: 70}
  task_38: {agent: agent_5, tick: 652}
  task_39: {agent: agent_2, tick: 703}
  task_40: {agent: agent_4, tick: 601}
  task_41: {agent: agent_1, tick: 608}
  task_42: {agent: agent_5, tick: 524}
  task_43: {agent: agent_1, tick: 238}
  task_44: {agent: agent_3, tick: 163}
  task_45: {agent: agent_6, tick: 51}
  task_46: {agent: agent_7, tick: 209}
  task_47: {agent: agent_9, tick: 244}
  task_48: {agent: agent_9, tick: 508}
  task_49: {agent: agent_3, tick: 428}
  task_50: {agent: agent_3, tick: 338}
  task_51: {agent: agent_4, tick: 692}
  task_52: {agent: agent_3, tick: 26}
  task_53: {agent: agent_4, tick: 138}
  task_54: {agent: agent_9, tick: 280}
  task_55: {agent: agent_4, tick: 240}
  task_56: {agent: agent_8, tick: 497}
  task_57: {agent: agent_3, tick: 114}
  task_58: {agent: agent_3, tick: 82}
  task_59: {agent: agent_4, tick: 665}
  task_60: {agent: agent_0, tick: 158}
  task_61: {agent: agent_0, tick: 323}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_7, tick: 136}
  task_64: {agent: agent_2, tick: 263}
  task_65: {agent: agent_5, tick: 160}
  task_66: {agent: agent_1, tick: 644}
  task_67: {agent: agent_1, tick: 696}
  task_68: {agent: agent_9, tick: 453}
  task_69: {agent: agent_3, tick: 565}
  task_70: {agent: agent_6, tick: 66}
  task_71: {agent: agent_8, tick: 335}
  task_72: {agent: agent_7, tick: 513}
  task_73: {agent: agent_9, tick: 129}
  task_74: {agent: agent_4, tick: 79}
  task_75: {agent: agent_4, tick: 174}
  task_76: {agent: agent_4, tick: 309}
  task_77: {agent: agent_2, tick: 642}
  task_78: {agent: agent_2, tick: 463}
  task_79: {agent: agent_4, tick: 565}
  task_80: {agent: agent_5, tick: 234}
  task_81: {agent: agent_0, tick: 484}
  task_82: {agent: agent_5, tick: 459}
  task_83: {agent: agent_0, tick: 421}
  task_84: {agent: agent_4, tick: 425}
  task_85: {agent: agent_6, tick: 304}
  task_86: {agent: agent_8, tick: 53}
  task_87: {agent: agent_9, tick: 616}
  task_88: {agent: agent_5, tick: 278}
  task_89: {agent: agent_5, tick: 607}
  task_90: {agent: agent_2, tick: 100}
  task_91: {agent: agent_0, tick: 235}
  task_92: {agent: agent_0, tick: 647}
  task_93: {agent: agent_2, tick: 167}
  task_94: {agent: agent_4, tick: 119}
  task_95: {agent: agent_5, tick: 308}
  task_96: {agent: agent_1, tick: 316}
  task_97: {agent: agent_1, tick: 46}
  task_98: {agent: agent_4, tick: 492}
  task_99: {agent: agent_5, tick: 370}
wall_time_s: 0.306576136
