mission: problem_2
approach: planner
seed: 122021
makespan_ticks: 785
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 160, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 472, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_1, tick: 403}
  task_2: {agent: agent_3, tick: 449}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_9, tick: 541}
  task_5: {agent: agent_3, tick: 355}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_5, tick: 742}
  task_10: {agent: agent_1, tick: 770}
  task_11: {agent: agent_8, tick: 597}
  task_12: {agent: agent_0, tick: 620}
  task_13: {agent: agent_9, tick: 718}
  task_14: {agent: agent_2, tick: 273}
  task_15: {agent: agent_5, tick: 357}
  task_16: {agent: agent_4, tick: 268}
  task_17: {agent: agent_7, tick: 576}
  task_18: {agent: agent_3, tick: 422}
  task_19: {agent: agent_3, tick: 704}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_5, tick: 614}
  task_22: {agent: agent_8, tick: 464}
  task_23: {agent: agent_7, tick: 442}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_6, tick: 563}
  task_29: {agent: agent_6, tick: 632}
  task_30: {agent: agent_5, tick: 555}
  task_31: {agent: agent_1, tick: 327}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_2, tick: 421}
  task_34: {agent: agent_4, tick: 784}
  task_35: {agent: agent_8, tick: 678}
  task_36: {agent: agent_8, tick: 547}
  task_37: {agent: agent_0, tick: 651}
  task_38: {agent: agent_4, tick: 646}
  task_39: {agent: agent_2, tick: 572}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_0, tick: 425}
  task_42: {agent: agent_5, tick: 320}
  task_43: {agent: agent_7, tick: 681}
  task_44: {agent: agent_4, tick: 433}
  task_45: {agent: agent_6, tick: 774}
  task_46: {agent: agent_1, tick: 371}
  task_47: {agent: agent_9, tick: 337}
  task_48: {agent: agent_9, tick: 737}
  task_49: {agent: agent_5, tick: 438}
  task_50: {agent: agent_5, tick: 472}
  task_51: {agent: agent_0, tick: 745}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_9, tick: 674}
  task_54: {agent: agent_7, tick: 728}
  task_55: {agent: agent_3, tick: 594}
  task_56: {agent: agent_5, tick: 658}
  task_57: {agent: agent_4, tick: 322}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_2, tick: 357}
  task_60: {agent: agent_6, tick: 316}
  task_61: {agent: agent_0, tick: 245}
  task_62: {agent: agent_7, tick: 290}
  task_63: {agent: agent_1, tick: 709}
  task_64: {agent: agent_6, tick: 257}
  task_65: {agent: agent_6, tick: 678}
  task_66: {agent: agent_7, tick: 622}
  task_67: {agent: agent_0, tick: 468}
  task_68: {agent: agent_1, tick: 620}
  task_69: {agent: agent_8, tick: 231}
  task_70: {agent: agent_6, tick: 719}
  task_71: {agent: agent_0, tick: 369}
  task_72: {agent: agent_1, tick: 550}
  task_73: {agent: agent_0, tick: 710}
  task_74: {agent: agent_8, tick: 657}
  task_75: {agent: agent_4, tick: 735}
  task_76: {agent: agent_8, tick: 291}
  task_77: {agent: agent_4, tick: 602}
  task_78: {agent: agent_4, tick: 398}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 230}
  task_82: {agent: agent_5, tick: 255}
  task_83: {agent: agent_6, tick: 367}
  task_84: {agent: agent_2, tick: 702}
  task_85: {agent: agent_8, tick: 406}
  task_86: {agent: agent_8, tick: 777}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_2, tick: 783}
  task_89: {agent: agent_6, tick: 443}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 622}
  task_92: {agent: agent_0, tick: 305}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_3, tick: 293}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_9, tick: 390}
  task_97: {agent: agent_1, tick: 294}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_3, tick: 777}
wall_time_s: 0.38486914
