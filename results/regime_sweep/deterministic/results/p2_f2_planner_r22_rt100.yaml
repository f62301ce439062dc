mission: problem_2
approach: planner
seed: 122022
makespan_ticks: 1019
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 186, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 438, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 1013}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_2, tick: 701}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_5, tick: 760}
  task_6: {agent: agent_1, tick: 606}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 360}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 800}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_4, tick: 913}
  task_14: {agent: agent_6, tick: 328}
  task_15: {agent: agent_3, tick: 817}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_7, tick: 729}
  task_18: {agent: agent_9, tick: 956}
  task_19: {agent: agent_5, tick: 369}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_4, tick: 1017}
  task_22: {agent: agent_9, tick: 891}
  task_23: {agent: agent_1, tick: 945}
  task_24: {agent: agent_9, tick: 359}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_9, tick: 778}
  task_27: {agent: agent_5, tick: 941}
  task_28: {agent: agent_6, tick: 768}
  task_29: {agent: agent_9, tick: 694}
  task_30: {agent: agent_6, tick: 963}
  task_31: {agent: agent_7, tick: 379}
  task_32: {agent: agent_3, tick: 1018}
  task_33: {agent: agent_3, tick: 430}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 794}
  task_37: {agent: agent_4, tick: 810}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_3, tick: 604}
  task_40: {agent: agent_6, tick: 701}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_2, tick: 943}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 691}
  task_45: {agent: agent_4, tick: 617}
  task_46: {agent: agent_7, tick: 661}
  task_47: {agent: agent_4, tick: 763}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_3, tick: 981}
  task_50: {agent: agent_5, tick: 920}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_4, tick: 869}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_4, tick: 962}
  task_57: {agent: agent_6, tick: 603}
  task_58: {agent: agent_3, tick: 365}
  task_59: {agent: agent_2, tick: 432}
  task_60: {agent: agent_9, tick: 432}
  task_61: {agent: agent_3, tick: 924}
  task_62: {agent: agent_7, tick: 983}
  task_63: {agent: agent_1, tick: 739}
  task_64: {agent: agent_2, tick: 767}
  task_65: {agent: agent_4, tick: 435}
  task_66: {agent: agent_7, tick: 588}
  task_67: {agent: agent_7, tick: 1016}
  task_68: {agent: agent_1, tick: 650}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 433}
  task_72: {agent: agent_1, tick: 433}
  task_73: {agent: agent_6, tick: 660}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_5, tick: 699}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_2, tick: 350}
  task_78: {agent: agent_2, tick: 610}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_4, tick: 390}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_2, tick: 878}
  task_83: {agent: agent_6, tick: 899}
  task_84: {agent: agent_2, tick: 1006}
  task_85: {agent: agent_9, tick: 1018}
  task_86: {agent: agent_3, tick: 681}
  task_87: {agent: agent_7, tick: 917}
  task_88: {agent: agent_6, tick: 837}
  task_89: {agent: agent_6, tick: 385}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 607}
  task_92: {agent: agent_3, tick: 853}
  task_93: {agent: agent_6, tick: 998}
  task_94: {agent: agent_5, tick: 842}
  task_95: {agent: agent_5, tick: 403}
  task_96: {agent: agent_1, tick: 375}
  task_97: {agent: agent_7, tick: 817}
  task_98: {agent: agent_3, tick: 761}
  task_99: {agent: agent_5, tick: 591}
wall_time_s: 0.384421442
