mission: problem_2
approach: glocal
seed: 122020
makespan_ticks: 1007
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 348, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_8, tick: 547, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 775}
  task_1: {agent: agent_9, tick: 358}
  task_2: {agent: agent_6, tick: 309}
  task_3: {agent: agent_6, tick: 185}
  task_4: {agent: agent_1, tick: 201}
  task_5: {agent: agent_6, tick: 380}
  task_6: {agent: agent_1, tick: 181}
  task_7: {agent: agent_1, tick: 376}
  task_8: {agent: agent_0, tick: 566}
  task_9: {agent: agent_7, tick: 393}
  task_10: {agent: agent_1, tick: 563}
  task_11: {agent: agent_4, tick: 110}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_0, tick: 377}
  task_14: {agent: agent_2, tick: 478}
  task_15: {agent: agent_5, tick: 235}
  task_16: {agent: agent_8, tick: 269}
  task_17: {agent: agent_1, tick: 117}
  task_18: {agent: agent_0, tick: 316}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 124}
  task_21: {agent: agent_8, tick: 452}
  task_22: {agent: agent_0, tick: 165}
  task_23: {agent: agent_9, tick: 459}
  task_24: {agent: agent_7, tick: 276}
  task_25: {agent: agent_5, tick: 268}
  task_26: {agent: agent_6, tick: 573}
  task_27: {agent: agent_5, tick: 282}
  task_28: {agent: agent_2, tick: 570}
  task_29: {agent: agent_3, tick: 1006}
  task_30: {agent: agent_3, tick: 424}
  task_31: {agent: agent_0, tick: 347}
  task_32: {agent: agent_3, tick: 619}
  task_33: {agent: agent_2, tick: 431}
  task_34: {agent: agent_3, tick: 164}
  task_35: {agent: agent_4, tick: 289}
  task_36: {agent: agent_3, tick: 197}
  task_37: {agent: agent_6, tick: 533}
  task_38: {agent: agent_2, tick: 518}
  task_39: {agent: agent_4, tick: 542}
  task_40: {agent: agent_2, tick: 267}
  task_41: {agent: agent_7, tick: 76}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 524}
  task_44: {agent: agent_4, tick: 574}
  task_45: {agent: agent_6, tick: 51}
  task_46: {agent: agent_9, tick: 572}
  task_47: {agent: agent_8, tick: 199}
  task_48: {agent: agent_3, tick: 243}
  task_49: {agent: agent_3, tick: 508}
  task_50: {agent: agent_3, tick: 314}
  task_51: {agent: agent_4, tick: 36}
  task_52: {agent: agent_4, tick: 333}
  task_53: {agent: agent_9, tick: 480}
  task_54: {agent: agent_7, tick: 571}
  task_55: {agent: agent_3, tick: 66}
  task_56: {agent: agent_4, tick: 156}
  task_57: {agent: agent_6, tick: 447}
  task_58: {agent: agent_4, tick: 416}
  task_59: {agent: agent_4, tick: 477}
  task_60: {agent: agent_9, tick: 546}
  task_61: {agent: agent_9, tick: 242}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 501}
  task_64: {agent: agent_4, tick: 214}
  task_65: {agent: agent_3, tick: 914}
  task_66: {agent: agent_7, tick: 111}
  task_67: {agent: agent_1, tick: 427}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_8, tick: 302}
  task_70: {agent: agent_6, tick: 66}
  task_71: {agent: agent_3, tick: 373}
  task_72: {agent: agent_0, tick: 44}
  task_73: {agent: agent_6, tick: 504}
  task_74: {agent: agent_4, tick: 268}
  task_75: {agent: agent_3, tick: 115}
  task_76: {agent: agent_8, tick: 362}
  task_77: {agent: agent_6, tick: 138}
  task_78: {agent: agent_2, tick: 352}
  task_79: {agent: agent_4, tick: 355}
  task_80: {agent: agent_3, tick: 855}
  task_81: {agent: agent_3, tick: 875}
  task_82: {agent: agent_3, tick: 684}
  task_83: {agent: agent_0, tick: 438}
  task_84: {agent: agent_2, tick: 138}
  task_85: {agent: agent_0, tick: 227}
  task_86: {agent: agent_8, tick: 119}
  task_87: {agent: agent_7, tick: 179}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_2, tick: 208}
  task_90: {agent: agent_3, tick: 586}
  task_91: {agent: agent_9, tick: 342}
  task_92: {agent: agent_0, tick: 487}
  task_93: {agent: agent_3, tick: 269}
  task_94: {agent: agent_6, tick: 268}
  task_95: {agent: agent_3, tick: 943}
  task_96: {agent: agent_1, tick: 297}
  task_97: {agent: agent_0, tick: 255}
  task_98: {agent: agent_3, tick: 741}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.122965961
