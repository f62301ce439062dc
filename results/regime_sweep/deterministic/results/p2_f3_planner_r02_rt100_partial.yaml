mission: problem_2
approach: planner
seed: 123002
makespan_ticks: 1028
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_3, tick: 375, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_8, tick: 800, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 983}
  task_1: {agent: agent_1, tick: 628}
  task_2: {agent: agent_2, tick: 1027}
  task_3: {agent: agent_6, tick: 516}
  task_4: {agent: agent_7, tick: 631}
  task_5: {agent: agent_2, tick: 724}
  task_6: {agent: agent_7, tick: 366}
  task_7: {agent: agent_1, tick: 706}
  task_8: {agent: agent_0, tick: 324}
  task_9: {agent: agent_9, tick: 678}
  task_10: {agent: agent_7, tick: 724}
  task_11: {agent: agent_4, tick: 533}
  task_12: {agent: agent_8, tick: 1000}
  task_13: {agent: agent_4, tick: 358}
  task_14: {agent: agent_2, tick: 303}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_8, tick: 664}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_4, tick: 659}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_8, tick: 618}
  task_21: {agent: agent_3, tick: 555}
  task_22: {agent: agent_0, tick: 778}
  task_23: {agent: agent_1, tick: 567}
  task_24: {agent: agent_7, tick: 572}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_5, tick: 628}
  task_29: {agent: agent_8, tick: 549}
  task_30: {agent: agent_4, tick: 327}
  task_31: {agent: agent_1, tick: 365}
  task_32: {agent: agent_3, tick: 690}
  task_33: {agent: agent_6, tick: 1022}
  task_34: {agent: agent_4, tick: 948}
  task_35: {agent: agent_5, tick: 786}
  task_36: {agent: agent_4, tick: 759}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_5, tick: 576}
  task_39: {agent: agent_2, tick: 539}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_9, tick: 796}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_9, tick: 339}
  task_44: {agent: agent_5, tick: 1022}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_1, tick: 325}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 303}
  task_49: {agent: agent_3, tick: 653}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_8, tick: 737}
  task_52: {agent: agent_8, tick: 764}
  task_53: {agent: agent_4, tick: 782}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 755}
  task_56: {agent: agent_4, tick: 580}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_0, tick: 687}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_1, tick: 745}
  task_63: {agent: agent_9, tick: 615}
  task_64: {agent: agent_5, tick: 358}
  task_65: {agent: agent_6, tick: 658}
  task_66: {agent: agent_9, tick: 521}
  task_67: {agent: agent_9, tick: 756}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_8, tick: 697}
  task_70: {agent: agent_5, tick: 651}
  task_71: {agent: agent_0, tick: 612}
  task_72: {agent: agent_7, tick: 989}
  task_73: {agent: agent_8, tick: 950}
  task_74: {agent: agent_4, tick: 1007}
  task_75: {agent: agent_5, tick: 941}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 368}
  task_78: {agent: agent_2, tick: 619}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_8, tick: 364}
  task_81: {agent: agent_6, tick: 620}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_6, tick: 757}
  task_84: {agent: agent_6, tick: 742}
  task_85: {agent: agent_4, tick: 722}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_6, tick: 596}
  task_89: {agent: agent_6, tick: 368}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_0, tick: 553}
  task_92: {agent: agent_0, tick: 1016}
  task_93: {agent: agent_2, tick: 965}
  task_94: {agent: agent_2, tick: 772}
  task_95: {agent: agent_3, tick: 762}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_1, tick: 503}
  task_98: {agent: agent_3, tick: 949}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.393797856
