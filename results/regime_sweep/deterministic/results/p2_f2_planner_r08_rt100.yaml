mission: problem_2
approach: planner
seed: 122008
makespan_ticks: 983
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 526, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 472}
  task_1: {agent: agent_0, tick: 648}
  task_2: {agent: agent_6, tick: 484}
  task_3: {agent: agent_2, tick: 383}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_6, tick: 394}
  task_6: {agent: agent_7, tick: 361}
  task_7: {agent: agent_0, tick: 938}
  task_8: {agent: agent_0, tick: 793}
  task_9: {agent: agent_8, tick: 893}
  task_10: {agent: agent_1, tick: 839}
  task_11: {agent: agent_4, tick: 823}
  task_12: {agent: agent_8, tick: 488}
  task_13: {agent: agent_0, tick: 502}
  task_14: {agent: agent_2, tick: 347}
  task_15: {agent: agent_5, tick: 719}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_7, tick: 461}
  task_18: {agent: agent_0, tick: 457}
  task_19: {agent: agent_5, tick: 494}
  task_20: {agent: agent_8, tick: 423}
  task_21: {agent: agent_4, tick: 728}
  task_22: {agent: agent_6, tick: 453}
  task_23: {agent: agent_1, tick: 479}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_4, tick: 476}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_2, tick: 667}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_7, tick: 961}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_3, tick: 310}
  task_35: {agent: agent_3, tick: 341}
  task_36: {agent: agent_5, tick: 974}
  task_37: {agent: agent_8, tick: 519}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_3, tick: 886}
  task_40: {agent: agent_4, tick: 519}
  task_41: {agent: agent_0, tick: 962}
  task_42: {agent: agent_5, tick: 787}
  task_43: {agent: agent_7, tick: 824}
  task_44: {agent: agent_8, tick: 676}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 295}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_0, tick: 521}
  task_49: {agent: agent_8, tick: 950}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_0, tick: 307}
  task_52: {agent: agent_8, tick: 732}
  task_53: {agent: agent_6, tick: 337}
  task_54: {agent: agent_7, tick: 871}
  task_55: {agent: agent_8, tick: 792}
  task_56: {agent: agent_4, tick: 772}
  task_57: {agent: agent_2, tick: 778}
  task_58: {agent: agent_4, tick: 367}
  task_59: {agent: agent_4, tick: 428}
  task_60: {agent: agent_0, tick: 362}
  task_61: {agent: agent_0, tick: 739}
  task_62: {agent: agent_1, tick: 734}
  task_63: {agent: agent_1, tick: 341}
  task_64: {agent: agent_5, tick: 892}
  task_65: {agent: agent_5, tick: 292}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_7, tick: 517}
  task_68: {agent: agent_1, tick: 927}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 478}
  task_71: {agent: agent_0, tick: 867}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_4, tick: 884}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_2, tick: 725}
  task_78: {agent: agent_3, tick: 966}
  task_79: {agent: agent_3, tick: 388}
  task_80: {agent: agent_5, tick: 367}
  task_81: {agent: agent_8, tick: 308}
  task_82: {agent: agent_3, tick: 676}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_2, tick: 888}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_3, tick: 807}
  task_87: {agent: agent_7, tick: 416}
  task_88: {agent: agent_5, tick: 411}
  task_89: {agent: agent_2, tick: 444}
  task_90: {agent: agent_2, tick: 982}
  task_91: {agent: agent_4, tick: 973}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_5, tick: 934}
  task_95: {agent: agent_8, tick: 342}
  task_96: {agent: agent_7, tick: 742}
  task_97: {agent: agent_1, tick: 511}
  task_98: {agent: agent_3, tick: 521}
  task_99: {agent: agent_3, tick: 774}
wall_time_s: 0.341308689
