mission: problem_2
approach: planner
seed: 122026
makespan_ticks: 909
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_4, tick: 522, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 555}
  task_1: {agent: agent_7, tick: 208}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_5, tick: 275}
  task_4: {agent: agent_7, tick: 420}
  task_5: {agent: agent_6, tick: 655}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_7, tick: 605}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 476}
  task_10: {agent: agent_0, tick: 650}
  task_11: {agent: agent_3, tick: 645}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_9, tick: 300}
  task_14: {agent: agent_5, tick: 309}
  task_15: {agent: agent_5, tick: 828}
  task_16: {agent: agent_5, tick: 352}
  task_17: {agent: agent_1, tick: 388}
  task_18: {agent: agent_0, tick: 502}
  task_19: {agent: agent_5, tick: 474}
  task_20: {agent: agent_0, tick: 344}
  task_21: {agent: agent_3, tick: 268}
  task_22: {agent: agent_6, tick: 597}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_1, tick: 299}
  task_25: {agent: agent_6, tick: 309}
  task_26: {agent: agent_0, tick: 255}
  task_27: {agent: agent_3, tick: 786}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_3, tick: 210}
  task_31: {agent: agent_0, tick: 429}
  task_32: {agent: agent_3, tick: 801}
  task_33: {agent: agent_2, tick: 291}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_3, tick: 325}
  task_37: {agent: agent_0, tick: 214}
  task_38: {agent: agent_5, tick: 393}
  task_39: {agent: agent_2, tick: 351}
  task_40: {agent: agent_6, tick: 840}
  task_41: {agent: agent_1, tick: 650}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_1, tick: 610}
  task_44: {agent: agent_3, tick: 420}
  task_45: {agent: agent_0, tick: 804}
  task_46: {agent: agent_9, tick: 340}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_6, tick: 418}
  task_49: {agent: agent_5, tick: 908}
  task_50: {agent: agent_3, tick: 765}
  task_51: {agent: agent_9, tick: 368}
  task_52: {agent: agent_9, tick: 395}
  task_53: {agent: agent_6, tick: 674}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_3, tick: 574}
  task_56: {agent: agent_3, tick: 692}
  task_57: {agent: agent_2, tick: 475}
  task_58: {agent: agent_3, tick: 905}
  task_59: {agent: agent_2, tick: 665}
  task_60: {agent: agent_6, tick: 487}
  task_61: {agent: agent_6, tick: 370}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_9, tick: 229}
  task_64: {agent: agent_2, tick: 564}
  task_65: {agent: agent_5, tick: 513}
  task_66: {agent: agent_7, tick: 470}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_7, tick: 249}
  task_69: {agent: agent_5, tick: 232}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_9, tick: 569}
  task_73: {agent: agent_9, tick: 465}
  task_74: {agent: agent_4, tick: 232}
  task_75: {agent: agent_4, tick: 272}
  task_76: {agent: agent_4, tick: 355}
  task_77: {agent: agent_6, tick: 908}
  task_78: {agent: agent_2, tick: 431}
  task_79: {agent: agent_3, tick: 473}
  task_80: {agent: agent_4, tick: 514}
  task_81: {agent: agent_0, tick: 845}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_0, tick: 701}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_9, tick: 722}
  task_86: {agent: agent_5, tick: 638}
  task_87: {agent: agent_7, tick: 686}
  task_88: {agent: agent_4, tick: 447}
  task_89: {agent: agent_6, tick: 781}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 742}
  task_95: {agent: agent_5, tick: 597}
  task_96: {agent: agent_7, tick: 351}
  task_97: {agent: agent_9, tick: 660}
  task_98: {agent: agent_5, tick: 772}
  task_99: {agent: agent_5, tick: 696}
wall_time_s: 0.334719492
