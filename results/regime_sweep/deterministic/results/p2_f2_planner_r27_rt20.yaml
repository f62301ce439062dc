mission: problem_2
approach: planner
seed: 122027
makespan_ticks: 882
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 157, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 327, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 541}
  task_1: {agent: agent_1, tick: 496}
  task_2: {agent: agent_2, tick: 880}
  task_3: {agent: agent_2, tick: 437}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_4, tick: 631}
  task_6: {agent: agent_7, tick: 636}
  task_7: {agent: agent_1, tick: 600}
  task_8: {agent: agent_9, tick: 309}
  task_9: {agent: agent_1, tick: 716}
  task_10: {agent: agent_7, tick: 730}
  task_11: {agent: agent_5, tick: 678}
  task_12: {agent: agent_0, tick: 528}
  task_13: {agent: agent_0, tick: 879}
  task_14: {agent: agent_4, tick: 323}
  task_15: {agent: agent_4, tick: 847}
  task_16: {agent: agent_8, tick: 881}
  task_17: {agent: agent_1, tick: 403}
  task_18: {agent: agent_9, tick: 653}
  task_19: {agent: agent_8, tick: 403}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_5, tick: 583}
  task_22: {agent: agent_9, tick: 589}
  task_23: {agent: agent_7, tick: 874}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_4, tick: 880}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 236}
  task_28: {agent: agent_2, tick: 500}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_2, tick: 824}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_8, tick: 251}
  task_33: {agent: agent_2, tick: 621}
  task_34: {agent: agent_4, tick: 542}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_4, tick: 574}
  task_37: {agent: agent_0, tick: 560}
  task_38: {agent: agent_6, tick: 256}
  task_39: {agent: agent_5, tick: 877}
  task_40: {agent: agent_2, tick: 656}
  task_41: {agent: agent_0, tick: 394}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 328}
  task_44: {agent: agent_5, tick: 837}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 508}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_0, tick: 849}
  task_49: {agent: agent_8, tick: 657}
  task_50: {agent: agent_8, tick: 691}
  task_51: {agent: agent_4, tick: 204}
  task_52: {agent: agent_9, tick: 489}
  task_53: {agent: agent_9, tick: 680}
  task_54: {agent: agent_7, tick: 263}
  task_55: {agent: agent_8, tick: 798}
  task_56: {agent: agent_5, tick: 627}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_5, tick: 787}
  task_60: {agent: agent_9, tick: 448}
  task_61: {agent: agent_0, tick: 760}
  task_62: {agent: agent_1, tick: 854}
  task_63: {agent: agent_1, tick: 790}
  task_64: {agent: agent_2, tick: 779}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_1, tick: 569}
  task_67: {agent: agent_0, tick: 263}
  task_68: {agent: agent_9, tick: 742}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 284}
  task_71: {agent: agent_9, tick: 870}
  task_72: {agent: agent_7, tick: 562}
  task_73: {agent: agent_0, tick: 618}
  task_74: {agent: agent_4, tick: 693}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 270}
  task_77: {agent: agent_2, tick: 557}
  task_78: {agent: agent_4, tick: 446}
  task_79: {agent: agent_8, tick: 831}
  task_80: {agent: agent_8, tick: 491}
  task_81: {agent: agent_0, tick: 428}
  task_82: {agent: agent_5, tick: 309}
  task_83: {agent: agent_0, tick: 802}
  task_84: {agent: agent_4, tick: 799}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_5, tick: 445}
  task_87: {agent: agent_1, tick: 455}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_2, tick: 390}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 811}
  task_92: {agent: agent_0, tick: 320}
  task_93: {agent: agent_2, tick: 243}
  task_94: {agent: agent_2, tick: 734}
  task_95: {agent: agent_5, tick: 405}
  task_96: {agent: agent_7, tick: 425}
  task_97: {agent: agent_1, tick: 239}
  task_98: {agent: agent_5, tick: 252}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.312427451
