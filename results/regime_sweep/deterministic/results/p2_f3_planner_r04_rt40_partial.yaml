mission: problem_2
approach: planner
seed: 123004
makespan_ticks: 834
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 193, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_8, tick: 550, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_4, tick: 671, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 258}
  task_1: {agent: agent_9, tick: 310}
  task_2: {agent: agent_5, tick: 425}
  task_3: {agent: agent_5, tick: 338}
  task_4: {agent: agent_9, tick: 656}
  task_5: {agent: agent_3, tick: 536}
  task_6: {agent: agent_7, tick: 379}
  task_7: {agent: agent_0, tick: 621}
  task_8: {agent: agent_6, tick: 537}
  task_9: {agent: agent_1, tick: 743}
  task_10: {agent: agent_1, tick: 651}
  task_11: {agent: agent_3, tick: 787}
  task_12: {agent: agent_0, tick: 745}
  task_13: {agent: agent_4, tick: 303}
  task_14: {agent: agent_5, tick: 302}
  task_15: {agent: agent_8, tick: 322}
  task_16: {agent: agent_5, tick: 56}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_9, tick: 462}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 91}
  task_21: {agent: agent_4, tick: 277}
  task_22: {agent: agent_3, tick: 641}
  task_23: {agent: agent_7, tick: 763}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_6, tick: 622}
  task_26: {agent: agent_0, tick: 325}
  task_27: {agent: agent_8, tick: 342}
  task_28: {agent: agent_2, tick: 639}
  task_29: {agent: agent_9, tick: 758}
  task_30: {agent: agent_3, tick: 833}
  task_31: {agent: agent_7, tick: 519}
  task_32: {agent: agent_4, tick: 745}
  task_33: {agent: agent_2, tick: 539}
  task_34: {agent: agent_4, tick: 500}
  task_35: {agent: agent_4, tick: 97}
  task_36: {agent: agent_3, tick: 737}
  task_37: {agent: agent_0, tick: 134}
  task_38: {agent: agent_2, tick: 817}
  task_39: {agent: agent_2, tick: 457}
  task_40: {agent: agent_2, tick: 259}
  task_41: {agent: agent_5, tick: 614}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_0, tick: 408}
  task_44: {agent: agent_3, tick: 419}
  task_45: {agent: agent_0, tick: 461}
  task_46: {agent: agent_5, tick: 486}
  task_47: {agent: agent_0, tick: 88}
  task_48: {agent: agent_9, tick: 280}
  task_49: {agent: agent_4, tick: 824}
  task_50: {agent: agent_8, tick: 378}
  task_51: {agent: agent_3, tick: 276}
  task_52: {agent: agent_0, tick: 268}
  task_53: {agent: agent_3, tick: 84}
  task_54: {agent: agent_7, tick: 184}
  task_55: {agent: agent_4, tick: 434}
  task_56: {agent: agent_8, tick: 806}
  task_57: {agent: agent_3, tick: 371}
  task_58: {agent: agent_3, tick: 338}
  task_59: {agent: agent_2, tick: 324}
  task_60: {agent: agent_9, tick: 368}
  task_61: {agent: agent_9, tick: 194}
  task_62: {agent: agent_5, tick: 746}
  task_63: {agent: agent_1, tick: 276}
  task_64: {agent: agent_4, tick: 146}
  task_65: {agent: agent_5, tick: 649}
  task_66: {agent: agent_7, tick: 295}
  task_67: {agent: agent_0, tick: 529}
  task_68: {agent: agent_7, tick: 424}
  task_69: {agent: agent_4, tick: 672}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_6, tick: 341}
  task_72: {agent: agent_1, tick: 102}
  task_73: {agent: agent_0, tick: 193}
  task_74: {agent: agent_3, tick: 140}
  task_75: {agent: agent_3, tick: 67}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 773}
  task_78: {agent: agent_2, tick: 405}
  task_79: {agent: agent_4, tick: 367}
  task_80: {agent: agent_8, tick: 169}
  task_81: {agent: agent_8, tick: 106}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_9, tick: 114}
  task_84: {agent: agent_6, tick: 282}
  task_85: {agent: agent_9, tick: 525}
  task_86: {agent: agent_5, tick: 112}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_5, tick: 805}
  task_89: {agent: agent_6, tick: 145}
  task_90: {agent: agent_6, tick: 786}
  task_91: {agent: agent_6, tick: 417}
  task_92: {agent: agent_6, tick: 667}
  task_93: {agent: agent_6, tick: 447}
  task_94: {agent: agent_3, tick: 180}
  task_95: {agent: agent_8, tick: 518}
  task_96: {agent: agent_0, tick: 791}
  task_97: {agent: agent_7, tick: 486}
  task_98: {agent: agent_8, tick: 472}
  task_99: {agent: agent_5, tick: 171}
wall_time_s: 0.488587203
