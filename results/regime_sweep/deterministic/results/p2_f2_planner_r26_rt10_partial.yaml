mission: problem_2
approach: planner
seed: 122026
makespan_ticks: 746
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_4, tick: 520, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 260}
  task_1: {agent: agent_9, tick: 295}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_5, tick: 517}
  task_4: {agent: agent_7, tick: 616}
  task_5: {agent: agent_2, tick: 516}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_7, tick: 270}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 331}
  task_10: {agent: agent_9, tick: 584}
  task_11: {agent: agent_3, tick: 454}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_3, tick: 485}
  task_14: {agent: agent_5, tick: 451}
  task_15: {agent: agent_3, tick: 676}
  task_16: {agent: agent_8, tick: 452}
  task_17: {agent: agent_9, tick: 424}
  task_18: {agent: agent_4, tick: 295}
  task_19: {agent: agent_5, tick: 723}
  task_20: {agent: agent_0, tick: 486}
  task_21: {agent: agent_3, tick: 574}
  task_22: {agent: agent_4, tick: 353}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_7, tick: 402}
  task_25: {agent: agent_2, tick: 728}
  task_26: {agent: agent_6, tick: 340}
  task_27: {agent: agent_8, tick: 269}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_2, tick: 662}
  task_31: {agent: agent_1, tick: 402}
  task_32: {agent: agent_3, tick: 628}
  task_33: {agent: agent_2, tick: 296}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_4, tick: 234}
  task_37: {agent: agent_0, tick: 219}
  task_38: {agent: agent_6, tick: 629}
  task_39: {agent: agent_6, tick: 220}
  task_40: {agent: agent_6, tick: 681}
  task_41: {agent: agent_1, tick: 225}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_0, tick: 573}
  task_44: {agent: agent_8, tick: 741}
  task_45: {agent: agent_0, tick: 743}
  task_46: {agent: agent_9, tick: 264}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_4, tick: 507}
  task_49: {agent: agent_8, tick: 237}
  task_50: {agent: agent_8, tick: 304}
  task_51: {agent: agent_0, tick: 274}
  task_52: {agent: agent_0, tick: 255}
  task_53: {agent: agent_3, tick: 346}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_3, tick: 280}
  task_56: {agent: agent_4, tick: 475}
  task_57: {agent: agent_2, tick: 424}
  task_58: {agent: agent_8, tick: 577}
  task_59: {agent: agent_6, tick: 745}
  task_60: {agent: agent_0, tick: 393}
  task_61: {agent: agent_4, tick: 743}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_7, tick: 573}
  task_64: {agent: agent_2, tick: 617}
  task_65: {agent: agent_6, tick: 483}
  task_66: {agent: agent_9, tick: 368}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_9, tick: 484}
  task_69: {agent: agent_5, tick: 564}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_0, tick: 318}
  task_73: {agent: agent_6, tick: 300}
  task_74: {agent: agent_3, tick: 402}
  task_75: {agent: agent_3, tick: 330}
  task_76: {agent: agent_8, tick: 387}
  task_77: {agent: agent_6, tick: 413}
  task_78: {agent: agent_2, tick: 380}
  task_79: {agent: agent_5, tick: 479}
  task_80: {agent: agent_5, tick: 340}
  task_81: {agent: agent_6, tick: 509}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_4, tick: 663}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_4, tick: 415}
  task_86: {agent: agent_5, tick: 397}
  task_87: {agent: agent_0, tick: 652}
  task_88: {agent: agent_6, tick: 562}
  task_89: {agent: agent_4, tick: 623}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 572}
  task_95: {agent: agent_8, tick: 653}
  task_96: {agent: agent_1, tick: 608}
  task_97: {agent: agent_1, tick: 706}
  task_98: {agent: agent_3, tick: 744}
  task_99: {agent: agent_5, tick: 648}
wall_time_s: 0.367474796
