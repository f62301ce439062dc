mission: problem_2
approach: planner
seed: 122002
makespan_ticks: 835
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 338, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 783}
  task_1: {agent: agent_1, tick: 161}
  task_2: {agent: agent_3, tick: 501}
  task_3: {agent: agent_5, tick: 131}
  task_4: {agent: agent_1, tick: 526}
  task_5: {agent: agent_2, tick: 578}
  task_6: {agent: agent_7, tick: 669}
  task_7: {agent: agent_7, tick: 134}
  task_8: {agent: agent_0, tick: 734}
  task_9: {agent: agent_1, tick: 684}
  task_10: {agent: agent_1, tick: 297}
  task_11: {agent: agent_8, tick: 620}
  task_12: {agent: agent_6, tick: 139}
  task_13: {agent: agent_8, tick: 455}
  task_14: {agent: agent_5, tick: 479}
  task_15: {agent: agent_8, tick: 833}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 260}
  task_18: {agent: agent_4, tick: 161}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_0, tick: 436}
  task_21: {agent: agent_8, tick: 510}
  task_22: {agent: agent_9, tick: 298}
  task_23: {agent: agent_7, tick: 506}
  task_24: {agent: agent_7, tick: 579}
  task_25: {agent: agent_2, tick: 296}
  task_26: {agent: agent_3, tick: 260}
  task_27: {agent: agent_5, tick: 325}
  task_28: {agent: agent_2, tick: 834}
  task_29: {agent: agent_4, tick: 824}
  task_30: {agent: agent_4, tick: 439}
  task_31: {agent: agent_8, tick: 579}
  task_32: {agent: agent_5, tick: 309}
  task_33: {agent: agent_2, tick: 772}
  task_34: {agent: agent_8, tick: 670}
  task_35: {agent: agent_4, tick: 224}
  task_36: {agent: agent_3, tick: 543}
  task_37: {agent: agent_0, tick: 487}
  task_38: {agent: agent_5, tick: 519}
  task_39: {agent: agent_6, tick: 89}
  task_40: {agent: agent_2, tick: 713}
  task_41: {agent: agent_0, tick: 99}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 265}
  task_44: {agent: agent_8, tick: 222}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_1, tick: 489}
  task_47: {agent: agent_3, tick: 180}
  task_48: {agent: agent_9, tick: 161}
  task_49: {agent: agent_4, tick: 524}
  task_50: {agent: agent_5, tick: 390}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_9, tick: 231}
  task_54: {agent: agent_1, tick: 799}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_8, tick: 554}
  task_57: {agent: agent_4, tick: 282}
  task_58: {agent: agent_5, tick: 248}
  task_59: {agent: agent_2, tick: 679}
  task_60: {agent: agent_8, tick: 740}
  task_61: {agent: agent_0, tick: 786}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 110}
  task_64: {agent: agent_5, tick: 740}
  task_65: {agent: agent_3, tick: 745}
  task_66: {agent: agent_1, tick: 577}
  task_67: {agent: agent_7, tick: 81}
  task_68: {agent: agent_7, tick: 714}
  task_69: {agent: agent_8, tick: 106}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 654}
  task_72: {agent: agent_8, tick: 129}
  task_73: {agent: agent_0, tick: 545}
  task_74: {agent: agent_5, tick: 833}
  task_75: {agent: agent_3, tick: 590}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 113}
  task_78: {agent: agent_3, tick: 330}
  task_79: {agent: agent_5, tick: 93}
  task_80: {agent: agent_4, tick: 708}
  task_81: {agent: agent_0, tick: 321}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_8, tick: 790}
  task_84: {agent: agent_2, tick: 250}
  task_85: {agent: agent_3, tick: 475}
  task_86: {agent: agent_8, tick: 304}
  task_87: {agent: agent_7, tick: 399}
  task_88: {agent: agent_4, tick: 751}
  task_89: {agent: agent_3, tick: 694}
  task_90: {agent: agent_2, tick: 416}
  task_91: {agent: agent_9, tick: 141}
  task_92: {agent: agent_4, tick: 591}
  task_93: {agent: agent_2, tick: 483}
  task_94: {agent: agent_5, tick: 782}
  task_95: {agent: agent_5, tick: 620}
  task_96: {agent: agent_7, tick: 816}
  task_97: {agent: agent_1, tick: 436}
  task_98: {agent: agent_3, tick: 832}
  task_99: {agent: agent_5, tick: 593}
wall_time_s: 0.326511257
