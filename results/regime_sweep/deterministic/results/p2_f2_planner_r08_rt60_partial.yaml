mission: problem_2
approach: planner
seed: 122008
makespan_ticks: 820
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_6, tick: 473, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 385}
  task_1: {agent: agent_7, tick: 769}
  task_2: {agent: agent_2, tick: 819}
  task_3: {agent: agent_4, tick: 587}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_2, tick: 783}
  task_6: {agent: agent_0, tick: 291}
  task_7: {agent: agent_7, tick: 424}
  task_8: {agent: agent_9, tick: 705}
  task_9: {agent: agent_1, tick: 381}
  task_10: {agent: agent_1, tick: 433}
  task_11: {agent: agent_3, tick: 281}
  task_12: {agent: agent_6, tick: 260}
  task_13: {agent: agent_9, tick: 277}
  task_14: {agent: agent_6, tick: 318}
  task_15: {agent: agent_8, tick: 449}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_7, tick: 585}
  task_18: {agent: agent_4, tick: 805}
  task_19: {agent: agent_5, tick: 817}
  task_20: {agent: agent_6, tick: 377}
  task_21: {agent: agent_3, tick: 383}
  task_22: {agent: agent_0, tick: 792}
  task_23: {agent: agent_0, tick: 467}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_0, tick: 625}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_6, tick: 574}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_0, tick: 390}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_3, tick: 704}
  task_35: {agent: agent_3, tick: 431}
  task_36: {agent: agent_3, tick: 661}
  task_37: {agent: agent_0, tick: 653}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_3, tick: 812}
  task_40: {agent: agent_4, tick: 630}
  task_41: {agent: agent_7, tick: 626}
  task_42: {agent: agent_2, tick: 391}
  task_43: {agent: agent_7, tick: 387}
  task_44: {agent: agent_4, tick: 351}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 706}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_9, tick: 296}
  task_49: {agent: agent_5, tick: 375}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_9, tick: 420}
  task_52: {agent: agent_4, tick: 290}
  task_53: {agent: agent_4, tick: 732}
  task_54: {agent: agent_1, tick: 631}
  task_55: {agent: agent_4, tick: 698}
  task_56: {agent: agent_3, tick: 328}
  task_57: {agent: agent_5, tick: 639}
  task_58: {agent: agent_5, tick: 694}
  task_59: {agent: agent_2, tick: 645}
  task_60: {agent: agent_0, tick: 344}
  task_61: {agent: agent_9, tick: 756}
  task_62: {agent: agent_7, tick: 311}
  task_63: {agent: agent_1, tick: 317}
  task_64: {agent: agent_2, tick: 264}
  task_65: {agent: agent_5, tick: 252}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_1, tick: 242}
  task_68: {agent: agent_7, tick: 746}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 598}
  task_71: {agent: agent_9, tick: 365}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_3, tick: 617}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_6, tick: 442}
  task_78: {agent: agent_4, tick: 421}
  task_79: {agent: agent_5, tick: 721}
  task_80: {agent: agent_8, tick: 670}
  task_81: {agent: agent_8, tick: 607}
  task_82: {agent: agent_2, tick: 437}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_6, tick: 807}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_8, tick: 810}
  task_87: {agent: agent_1, tick: 706}
  task_88: {agent: agent_6, tick: 655}
  task_89: {agent: agent_6, tick: 732}
  task_90: {agent: agent_5, tick: 453}
  task_91: {agent: agent_9, tick: 613}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_2, tick: 721}
  task_95: {agent: agent_8, tick: 265}
  task_96: {agent: agent_1, tick: 791}
  task_97: {agent: agent_0, tick: 736}
  task_98: {agent: agent_8, tick: 743}
  task_99: {agent: agent_8, tick: 328}
wall_time_s: 0.376265318
