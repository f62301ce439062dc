mission: problem_2
approach: planner
seed: 122026
makespan_ticks: 939
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_4, tick: 537, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 585}
  task_1: {agent: agent_7, tick: 223}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_5, tick: 290}
  task_4: {agent: agent_7, tick: 435}
  task_5: {agent: agent_6, tick: 685}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_7, tick: 635}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 491}
  task_10: {agent: agent_0, tick: 680}
  task_11: {agent: agent_3, tick: 675}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_9, tick: 315}
  task_14: {agent: agent_5, tick: 324}
  task_15: {agent: agent_5, tick: 858}
  task_16: {agent: agent_5, tick: 367}
  task_17: {agent: agent_1, tick: 403}
  task_18: {agent: agent_0, tick: 517}
  task_19: {agent: agent_5, tick: 489}
  task_20: {agent: agent_0, tick: 359}
  task_21: {agent: agent_3, tick: 283}
  task_22: {agent: agent_6, tick: 627}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_1, tick: 314}
  task_25: {agent: agent_6, tick: 324}
  task_26: {agent: agent_0, tick: 270}
  task_27: {agent: agent_3, tick: 816}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_3, tick: 225}
  task_31: {agent: agent_0, tick: 444}
  task_32: {agent: agent_3, tick: 831}
  task_33: {agent: agent_2, tick: 306}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_3, tick: 340}
  task_37: {agent: agent_0, tick: 229}
  task_38: {agent: agent_5, tick: 408}
  task_39: {agent: agent_2, tick: 366}
  task_40: {agent: agent_6, tick: 870}
  task_41: {agent: agent_1, tick: 680}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_1, tick: 640}
  task_44: {agent: agent_3, tick: 435}
  task_45: {agent: agent_0, tick: 834}
  task_46: {agent: agent_9, tick: 355}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_6, tick: 433}
  task_49: {agent: agent_5, tick: 938}
  task_50: {agent: agent_3, tick: 795}
  task_51: {agent: agent_9, tick: 383}
  task_52: {agent: agent_9, tick: 410}
  task_53: {agent: agent_6, tick: 704}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_3, tick: 604}
  task_56: {agent: agent_3, tick: 722}
  task_57: {agent: agent_2, tick: 490}
  task_58: {agent: agent_3, tick: 935}
  task_59: {agent: agent_2, tick: 695}
  task_60: {agent: agent_6, tick: 502}
  task_61: {agent: agent_6, tick: 385}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_9, tick: 244}
  task_64: {agent: agent_2, tick: 594}
  task_65: {agent: agent_5, tick: 528}
  task_66: {agent: agent_7, tick: 485}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_7, tick: 264}
  task_69: {agent: agent_5, tick: 247}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_9, tick: 599}
  task_73: {agent: agent_9, tick: 480}
  task_74: {agent: agent_4, tick: 247}
  task_75: {agent: agent_4, tick: 287}
  task_76: {agent: agent_4, tick: 370}
  task_77: {agent: agent_6, tick: 938}
  task_78: {agent: agent_2, tick: 446}
  task_79: {agent: agent_3, tick: 488}
  task_80: {agent: agent_4, tick: 529}
  task_81: {agent: agent_0, tick: 875}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_0, tick: 731}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_9, tick: 752}
  task_86: {agent: agent_5, tick: 668}
  task_87: {agent: agent_7, tick: 716}
  task_88: {agent: agent_4, tick: 462}
  task_89: {agent: agent_6, tick: 811}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 772}
  task_95: {agent: agent_5, tick: 627}
  task_96: {agent: agent_7, tick: 366}
  task_97: {agent: agent_9, tick: 690}
  task_98: {agent: agent_5, tick: 802}
  task_99: {agent: agent_5, tick: 726}
wall_time_s: 0.360834328
