mission: problem_2
approach: adaptive
seed: 122009
makespan_ticks: 824
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 401, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 625, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 568}
  task_1: {agent: agent_7, tick: 295}
  task_2: {agent: agent_2, tick: 167}
  task_3: {agent: agent_2, tick: 470}
  task_4: {agent: agent_7, tick: 64}
  task_5: {agent: agent_2, tick: 239}
  task_6: {agent: agent_7, tick: 357}
  task_7: {agent: agent_7, tick: 195}
  task_8: {agent: agent_0, tick: 735}
  task_9: {agent: agent_9, tick: 546}
  task_10: {agent: agent_1, tick: 532}
  task_11: {agent: agent_8, tick: 218}
  task_12: {agent: agent_6, tick: 599}
  task_13: {agent: agent_9, tick: 471}
  task_14: {agent: agent_2, tick: 504}
  task_15: {agent: agent_3, tick: 128}
  task_16: {agent: agent_8, tick: 479}
  task_17: {agent: agent_7, tick: 53}
  task_18: {agent: agent_4, tick: 220}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 178}
  task_21: {agent: agent_8, tick: 320}
  task_22: {agent: agent_9, tick: 304}
  task_23: {agent: agent_7, tick: 513}
  task_24: {agent: agent_1, tick: 814}
  task_25: {agent: agent_3, tick: 86}
  task_26: {agent: agent_9, tick: 39}
  task_27: {agent: agent_3, tick: 58}
  task_28: {agent: agent_6, tick: 189}
  task_29: {agent: agent_6, tick: 319}
  task_30: {agent: agent_2, tick: 70}
  task_31: {agent: agent_7, tick: 579}
  task_32: {agent: agent_4, tick: 389}
  task_33: {agent: agent_6, tick: 776}
  task_34: {agent: agent_5, tick: 153}
  task_35: {agent: agent_8, tick: 162}
  task_36: {agent: agent_4, tick: 159}
  task_37: {agent: agent_9, tick: 66}
  task_38: {agent: agent_6, tick: 472}
  task_39: {agent: agent_6, tick: 694}
  task_40: {agent: agent_3, tick: 282}
  task_41: {agent: agent_0, tick: 31}
  task_42: {agent: agent_2, tick: 610}
  task_43: {agent: agent_1, tick: 233}
  task_44: {agent: agent_8, tick: 823}
  task_45: {agent: agent_6, tick: 118}
  task_46: {agent: agent_0, tick: 374}
  task_47: {agent: agent_6, tick: 549}
  task_48: {agent: agent_0, tick: 279}
  task_49: {agent: agent_5, tick: 762}
  task_50: {agent: agent_5, tick: 797}
  task_51: {agent: agent_8, tick: 128}
  task_52: {agent: agent_8, tick: 596}
  task_53: {agent: agent_0, tick: 452}
  task_54: {agent: agent_9, tick: 103}
  task_55: {agent: agent_5, tick: 86}
  task_56: {agent: agent_8, tick: 265}
  task_57: {agent: agent_3, tick: 369}
  task_58: {agent: agent_3, tick: 337}
  task_59: {agent: agent_3, tick: 498}
  task_60: {agent: agent_0, tick: 348}
  task_61: {agent: agent_0, tick: 175}
  task_62: {agent: agent_7, tick: 158}
  task_63: {agent: agent_0, tick: 801}
  task_64: {agent: agent_4, tick: 277}
  task_65: {agent: agent_5, tick: 399}
  task_66: {agent: agent_7, tick: 233}
  task_67: {agent: agent_1, tick: 142}
  task_68: {agent: agent_9, tick: 622}
  task_69: {agent: agent_5, tick: 311}
  task_70: {agent: agent_6, tick: 133}
  task_71: {agent: agent_0, tick: 247}
  task_72: {agent: agent_7, tick: 98}
  task_73: {agent: agent_8, tick: 559}
  task_74: {agent: agent_4, tick: 79}
  task_75: {agent: agent_5, tick: 195}
  task_76: {agent: agent_5, tick: 278}
  task_77: {agent: agent_6, tick: 246}
  task_78: {agent: agent_2, tick: 351}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_5, tick: 517}
  task_81: {agent: agent_0, tick: 565}
  task_82: {agent: agent_2, tick: 805}
  task_83: {agent: agent_3, tick: 150}
  task_84: {agent: agent_3, tick: 206}
  task_85: {agent: agent_9, tick: 366}
  task_86: {agent: agent_8, tick: 748}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_6, tick: 50}
  task_89: {agent: agent_6, tick: 368}
  task_90: {agent: agent_2, tick: 734}
  task_91: {agent: agent_4, tick: 364}
  task_92: {agent: agent_0, tick: 105}
  task_93: {agent: agent_2, tick: 105}
  task_94: {agent: agent_4, tick: 119}
  task_95: {agent: agent_5, tick: 363}
  task_96: {agent: agent_1, tick: 311}
  task_97: {agent: agent_7, tick: 546}
  task_98: {agent: agent_5, tick: 617}
  task_99: {agent: agent_3, tick: 602}
wall_time_s: 0.335884257
