mission: problem_2
approach: planner
seed: 122008
makespan_ticks: 900
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_6, tick: 513, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 425}
  task_1: {agent: agent_7, tick: 849}
  task_2: {agent: agent_2, tick: 899}
  task_3: {agent: agent_4, tick: 667}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_2, tick: 863}
  task_6: {agent: agent_0, tick: 331}
  task_7: {agent: agent_7, tick: 464}
  task_8: {agent: agent_9, tick: 785}
  task_9: {agent: agent_1, tick: 421}
  task_10: {agent: agent_1, tick: 473}
  task_11: {agent: agent_3, tick: 321}
  task_12: {agent: agent_6, tick: 300}
  task_13: {agent: agent_9, tick: 317}
  task_14: {agent: agent_6, tick: 358}
  task_15: {agent: agent_8, tick: 489}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_7, tick: 665}
  task_18: {agent: agent_4, tick: 885}
  task_19: {agent: agent_5, tick: 897}
  task_20: {agent: agent_6, tick: 417}
  task_21: {agent: agent_3, tick: 423}
  task_22: {agent: agent_0, tick: 872}
  task_23: {agent: agent_0, tick: 507}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_0, tick: 705}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_6, tick: 654}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_0, tick: 430}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_3, tick: 784}
  task_35: {agent: agent_3, tick: 471}
  task_36: {agent: agent_3, tick: 741}
  task_37: {agent: agent_0, tick: 733}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_3, tick: 892}
  task_40: {agent: agent_4, tick: 710}
  task_41: {agent: agent_7, tick: 706}
  task_42: {agent: agent_2, tick: 431}
  task_43: {agent: agent_7, tick: 427}
  task_44: {agent: agent_4, tick: 391}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 786}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_9, tick: 336}
  task_49: {agent: agent_5, tick: 415}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_9, tick: 460}
  task_52: {agent: agent_4, tick: 330}
  task_53: {agent: agent_4, tick: 812}
  task_54: {agent: agent_1, tick: 711}
  task_55: {agent: agent_4, tick: 778}
  task_56: {agent: agent_3, tick: 368}
  task_57: {agent: agent_5, tick: 719}
  task_58: {agent: agent_5, tick: 774}
  task_59: {agent: agent_2, tick: 725}
  task_60: {agent: agent_0, tick: 384}
  task_61: {agent: agent_9, tick: 836}
  task_62: {agent: agent_7, tick: 351}
  task_63: {agent: agent_1, tick: 357}
  task_64: {agent: agent_2, tick: 304}
  task_65: {agent: agent_5, tick: 292}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_1, tick: 282}
  task_68: {agent: agent_7, tick: 826}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 678}
  task_71: {agent: agent_9, tick: 405}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_3, tick: 697}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_6, tick: 482}
  task_78: {agent: agent_4, tick: 461}
  task_79: {agent: agent_5, tick: 801}
  task_80: {agent: agent_8, tick: 750}
  task_81: {agent: agent_8, tick: 687}
  task_82: {agent: agent_2, tick: 477}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_6, tick: 887}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_8, tick: 890}
  task_87: {agent: agent_1, tick: 786}
  task_88: {agent: agent_6, tick: 735}
  task_89: {agent: agent_6, tick: 812}
  task_90: {agent: agent_5, tick: 493}
  task_91: {agent: agent_9, tick: 693}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_2, tick: 801}
  task_95: {agent: agent_8, tick: 305}
  task_96: {agent: agent_1, tick: 871}
  task_97: {agent: agent_0, tick: 816}
  task_98: {agent: agent_8, tick: 823}
  task_99: {agent: agent_8, tick: 368}
wall_time_s: 0.401190063
