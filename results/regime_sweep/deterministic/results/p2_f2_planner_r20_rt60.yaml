mission: problem_2
approach: planner
seed: 122020
makespan_ticks: 856
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 348, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 596, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 553}
  task_1: {agent: agent_1, tick: 480}
  task_2: {agent: agent_6, tick: 309}
  task_3: {agent: agent_6, tick: 185}
  task_4: {agent: agent_1, tick: 201}
  task_5: {agent: agent_6, tick: 457}
  task_6: {agent: agent_1, tick: 181}
  task_7: {agent: agent_9, tick: 774}
  task_8: {agent: agent_9, tick: 549}
  task_9: {agent: agent_1, tick: 819}
  task_10: {agent: agent_7, tick: 468}
  task_11: {agent: agent_4, tick: 110}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_0, tick: 435}
  task_14: {agent: agent_3, tick: 709}
  task_15: {agent: agent_5, tick: 235}
  task_16: {agent: agent_8, tick: 269}
  task_17: {agent: agent_1, tick: 117}
  task_18: {agent: agent_0, tick: 316}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 124}
  task_21: {agent: agent_8, tick: 573}
  task_22: {agent: agent_0, tick: 165}
  task_23: {agent: agent_1, tick: 708}
  task_24: {agent: agent_7, tick: 276}
  task_25: {agent: agent_5, tick: 268}
  task_26: {agent: agent_0, tick: 559}
  task_27: {agent: agent_5, tick: 282}
  task_28: {agent: agent_2, tick: 714}
  task_29: {agent: agent_9, tick: 739}
  task_30: {agent: agent_6, tick: 519}
  task_31: {agent: agent_0, tick: 347}
  task_32: {agent: agent_8, tick: 480}
  task_33: {agent: agent_2, tick: 577}
  task_34: {agent: agent_3, tick: 164}
  task_35: {agent: agent_4, tick: 289}
  task_36: {agent: agent_3, tick: 197}
  task_37: {agent: agent_0, tick: 684}
  task_38: {agent: agent_2, tick: 755}
  task_39: {agent: agent_2, tick: 828}
  task_40: {agent: agent_2, tick: 267}
  task_41: {agent: agent_7, tick: 76}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 800}
  task_44: {agent: agent_4, tick: 855}
  task_45: {agent: agent_6, tick: 51}
  task_46: {agent: agent_1, tick: 517}
  task_47: {agent: agent_8, tick: 199}
  task_48: {agent: agent_3, tick: 243}
  task_49: {agent: agent_3, tick: 831}
  task_50: {agent: agent_3, tick: 314}
  task_51: {agent: agent_4, tick: 36}
  task_52: {agent: agent_4, tick: 333}
  task_53: {agent: agent_0, tick: 475}
  task_54: {agent: agent_7, tick: 736}
  task_55: {agent: agent_3, tick: 66}
  task_56: {agent: agent_4, tick: 156}
  task_57: {agent: agent_2, tick: 509}
  task_58: {agent: agent_3, tick: 536}
  task_59: {agent: agent_3, tick: 597}
  task_60: {agent: agent_0, tick: 823}
  task_61: {agent: agent_9, tick: 242}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_7, tick: 537}
  task_64: {agent: agent_4, tick: 214}
  task_65: {agent: agent_4, tick: 591}
  task_66: {agent: agent_7, tick: 111}
  task_67: {agent: agent_7, tick: 584}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_8, tick: 302}
  task_70: {agent: agent_6, tick: 66}
  task_71: {agent: agent_9, tick: 468}
  task_72: {agent: agent_0, tick: 44}
  task_73: {agent: agent_0, tick: 743}
  task_74: {agent: agent_4, tick: 268}
  task_75: {agent: agent_3, tick: 115}
  task_76: {agent: agent_8, tick: 451}
  task_77: {agent: agent_6, tick: 138}
  task_78: {agent: agent_2, tick: 464}
  task_79: {agent: agent_4, tick: 421}
  task_80: {agent: agent_4, tick: 730}
  task_81: {agent: agent_9, tick: 803}
  task_82: {agent: agent_6, tick: 786}
  task_83: {agent: agent_3, tick: 430}
  task_84: {agent: agent_2, tick: 138}
  task_85: {agent: agent_0, tick: 227}
  task_86: {agent: agent_8, tick: 119}
  task_87: {agent: agent_7, tick: 179}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_2, tick: 208}
  task_90: {agent: agent_6, tick: 714}
  task_91: {agent: agent_9, tick: 342}
  task_92: {agent: agent_6, tick: 833}
  task_93: {agent: agent_3, tick: 269}
  task_94: {agent: agent_6, tick: 268}
  task_95: {agent: agent_4, tick: 767}
  task_96: {agent: agent_1, tick: 297}
  task_97: {agent: agent_0, tick: 255}
  task_98: {agent: agent_4, tick: 518}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.308403542
