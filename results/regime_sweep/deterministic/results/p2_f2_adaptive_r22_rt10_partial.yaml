mission: problem_2
approach: adaptive
seed: 122022
makespan_ticks: 796
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 186, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 500, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 381}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_6, tick: 419}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_4, tick: 795}
  task_6: {agent: agent_7, tick: 467}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 362}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 469}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_8, tick: 240}
  task_14: {agent: agent_2, tick: 417}
  task_15: {agent: agent_8, tick: 711}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_0, tick: 585}
  task_18: {agent: agent_6, tick: 392}
  task_19: {agent: agent_3, tick: 617}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_4, tick: 613}
  task_22: {agent: agent_4, tick: 737}
  task_23: {agent: agent_9, tick: 248}
  task_24: {agent: agent_1, tick: 630}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_4, tick: 353}
  task_27: {agent: agent_3, tick: 310}
  task_28: {agent: agent_2, tick: 596}
  task_29: {agent: agent_3, tick: 403}
  task_30: {agent: agent_4, tick: 555}
  task_31: {agent: agent_1, tick: 684}
  task_32: {agent: agent_3, tick: 324}
  task_33: {agent: agent_2, tick: 266}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 789}
  task_37: {agent: agent_6, tick: 234}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_2, tick: 661}
  task_40: {agent: agent_2, tick: 369}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_3, tick: 749}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 305}
  task_45: {agent: agent_6, tick: 774}
  task_46: {agent: agent_1, tick: 369}
  task_47: {agent: agent_6, tick: 696}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_8, tick: 791}
  task_50: {agent: agent_5, tick: 554}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_6, tick: 320}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_4, tick: 657}
  task_57: {agent: agent_6, tick: 271}
  task_58: {agent: agent_8, tick: 601}
  task_59: {agent: agent_2, tick: 336}
  task_60: {agent: agent_4, tick: 440}
  task_61: {agent: agent_0, tick: 414}
  task_62: {agent: agent_7, tick: 231}
  task_63: {agent: agent_7, tick: 319}
  task_64: {agent: agent_5, tick: 664}
  task_65: {agent: agent_5, tick: 385}
  task_66: {agent: agent_9, tick: 612}
  task_67: {agent: agent_7, tick: 366}
  task_68: {agent: agent_7, tick: 645}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_3, tick: 293}
  task_72: {agent: agent_8, tick: 312}
  task_73: {agent: agent_6, tick: 615}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_5, tick: 746}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_4, tick: 252}
  task_78: {agent: agent_2, tick: 740}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_5, tick: 340}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_3, tick: 684}
  task_83: {agent: agent_8, tick: 668}
  task_84: {agent: agent_5, tick: 469}
  task_85: {agent: agent_6, tick: 485}
  task_86: {agent: agent_3, tick: 537}
  task_87: {agent: agent_7, tick: 587}
  task_88: {agent: agent_3, tick: 466}
  task_89: {agent: agent_2, tick: 473}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 271}
  task_92: {agent: agent_3, tick: 794}
  task_93: {agent: agent_5, tick: 599}
  task_94: {agent: agent_5, tick: 706}
  task_95: {agent: agent_8, tick: 423}
  task_96: {agent: agent_1, tick: 285}
  task_97: {agent: agent_7, tick: 707}
  task_98: {agent: agent_5, tick: 252}
  task_99: {agent: agent_8, tick: 486}
wall_time_s: 0.330655463
