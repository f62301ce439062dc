mission: problem_2
approach: planner
seed: 122021
makespan_ticks: 824
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 160, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 552, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_1, tick: 683}
  task_2: {agent: agent_4, tick: 524}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_7, tick: 740}
  task_5: {agent: agent_2, tick: 495}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_0, tick: 215}
  task_10: {agent: agent_7, tick: 677}
  task_11: {agent: agent_4, tick: 491}
  task_12: {agent: agent_8, tick: 800}
  task_13: {agent: agent_9, tick: 329}
  task_14: {agent: agent_6, tick: 302}
  task_15: {agent: agent_4, tick: 264}
  task_16: {agent: agent_5, tick: 616}
  task_17: {agent: agent_9, tick: 447}
  task_18: {agent: agent_6, tick: 808}
  task_19: {agent: agent_4, tick: 785}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_8, tick: 358}
  task_22: {agent: agent_8, tick: 463}
  task_23: {agent: agent_1, tick: 407}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_2, tick: 798}
  task_29: {agent: agent_6, tick: 363}
  task_30: {agent: agent_2, tick: 361}
  task_31: {agent: agent_8, tick: 390}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_2, tick: 687}
  task_34: {agent: agent_5, tick: 783}
  task_35: {agent: agent_5, tick: 429}
  task_36: {agent: agent_5, tick: 815}
  task_37: {agent: agent_8, tick: 709}
  task_38: {agent: agent_4, tick: 659}
  task_39: {agent: agent_6, tick: 522}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_9, tick: 190}
  task_42: {agent: agent_2, tick: 232}
  task_43: {agent: agent_7, tick: 293}
  task_44: {agent: agent_8, tick: 751}
  task_45: {agent: agent_9, tick: 686}
  task_46: {agent: agent_7, tick: 190}
  task_47: {agent: agent_9, tick: 608}
  task_48: {agent: agent_8, tick: 295}
  task_49: {agent: agent_4, tick: 345}
  task_50: {agent: agent_8, tick: 608}
  task_51: {agent: agent_0, tick: 403}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_8, tick: 489}
  task_54: {agent: agent_7, tick: 340}
  task_55: {agent: agent_5, tick: 398}
  task_56: {agent: agent_4, tick: 440}
  task_57: {agent: agent_6, tick: 698}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_2, tick: 623}
  task_60: {agent: agent_6, tick: 239}
  task_61: {agent: agent_9, tick: 819}
  task_62: {agent: agent_1, tick: 255}
  task_63: {agent: agent_1, tick: 633}
  task_64: {agent: agent_5, tick: 525}
  task_65: {agent: agent_5, tick: 220}
  task_66: {agent: agent_1, tick: 510}
  task_67: {agent: agent_1, tick: 756}
  task_68: {agent: agent_0, tick: 291}
  task_69: {agent: agent_8, tick: 243}
  task_70: {agent: agent_2, tick: 821}
  task_71: {agent: agent_9, tick: 274}
  task_72: {agent: agent_7, tick: 774}
  task_73: {agent: agent_6, tick: 668}
  task_74: {agent: agent_5, tick: 481}
  task_75: {agent: agent_8, tick: 525}
  task_76: {agent: agent_8, tick: 210}
  task_77: {agent: agent_2, tick: 748}
  task_78: {agent: agent_6, tick: 601}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_4, tick: 823}
  task_82: {agent: agent_2, tick: 167}
  task_83: {agent: agent_9, tick: 390}
  task_84: {agent: agent_2, tick: 295}
  task_85: {agent: agent_0, tick: 505}
  task_86: {agent: agent_4, tick: 705}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_6, tick: 426}
  task_89: {agent: agent_5, tick: 676}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 360}
  task_92: {agent: agent_4, tick: 234}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 432}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_9, tick: 540}
  task_97: {agent: agent_7, tick: 436}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_5, tick: 292}
wall_time_s: 0.391810318
