mission: problem_2
approach: planner
seed: 123002
makespan_ticks: 797
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 390, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 663, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 608}
  task_1: {agent: agent_1, tick: 214}
  task_2: {agent: agent_3, tick: 775}
  task_3: {agent: agent_5, tick: 313}
  task_4: {agent: agent_5, tick: 438}
  task_5: {agent: agent_5, tick: 612}
  task_6: {agent: agent_7, tick: 652}
  task_7: {agent: agent_7, tick: 493}
  task_8: {agent: agent_0, tick: 180}
  task_9: {agent: agent_7, tick: 314}
  task_10: {agent: agent_1, tick: 297}
  task_11: {agent: agent_8, tick: 580}
  task_12: {agent: agent_6, tick: 507}
  task_13: {agent: agent_4, tick: 294}
  task_14: {agent: agent_6, tick: 322}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_8, tick: 240}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_6, tick: 731}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 289}
  task_21: {agent: agent_3, tick: 698}
  task_22: {agent: agent_6, tick: 653}
  task_23: {agent: agent_8, tick: 481}
  task_24: {agent: agent_7, tick: 796}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_4, tick: 489}
  task_29: {agent: agent_0, tick: 406}
  task_30: {agent: agent_2, tick: 610}
  task_31: {agent: agent_1, tick: 384}
  task_32: {agent: agent_5, tick: 722}
  task_33: {agent: agent_2, tick: 455}
  task_34: {agent: agent_5, tick: 655}
  task_35: {agent: agent_5, tick: 494}
  task_36: {agent: agent_8, tick: 619}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_3, tick: 289}
  task_39: {agent: agent_2, tick: 333}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_7, tick: 517}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 456}
  task_44: {agent: agent_3, tick: 214}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_7, tick: 229}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 313}
  task_49: {agent: agent_3, tick: 602}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_8, tick: 276}
  task_52: {agent: agent_6, tick: 553}
  task_53: {agent: agent_8, tick: 418}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 257}
  task_56: {agent: agent_3, tick: 742}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_0, tick: 630}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_7, tick: 551}
  task_63: {agent: agent_0, tick: 246}
  task_64: {agent: agent_4, tick: 263}
  task_65: {agent: agent_4, tick: 569}
  task_66: {agent: agent_5, tick: 787}
  task_67: {agent: agent_0, tick: 328}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_5, tick: 343}
  task_70: {agent: agent_4, tick: 513}
  task_71: {agent: agent_0, tick: 555}
  task_72: {agent: agent_7, tick: 692}
  task_73: {agent: agent_6, tick: 457}
  task_74: {agent: agent_5, tick: 546}
  task_75: {agent: agent_8, tick: 523}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 517}
  task_78: {agent: agent_2, tick: 280}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_3, tick: 462}
  task_81: {agent: agent_0, tick: 451}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_4, tick: 693}
  task_84: {agent: agent_2, tick: 726}
  task_85: {agent: agent_0, tick: 755}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_4, tick: 779}
  task_89: {agent: agent_3, tick: 346}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_4, tick: 386}
  task_92: {agent: agent_0, tick: 290}
  task_93: {agent: agent_2, tick: 785}
  task_94: {agent: agent_6, tick: 782}
  task_95: {agent: agent_3, tick: 387}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_8, tick: 339}
  task_98: {agent: agent_4, tick: 657}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.379415328
