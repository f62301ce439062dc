mission: problem_2
approach: adaptive
seed: 122027
makespan_ticks: 838
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 157, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 309, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 1, agents: 1}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 570}
  task_1: {agent: agent_0, tick: 516}
  task_2: {agent: agent_5, tick: 837}
  task_3: {agent: agent_2, tick: 822}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_5, tick: 773}
  task_6: {agent: agent_0, tick: 640}
  task_7: {agent: agent_1, tick: 561}
  task_8: {agent: agent_9, tick: 291}
  task_9: {agent: agent_7, tick: 702}
  task_10: {agent: agent_1, tick: 461}
  task_11: {agent: agent_4, tick: 635}
  task_12: {agent: agent_8, tick: 675}
  task_13: {agent: agent_0, tick: 445}
  task_14: {agent: agent_4, tick: 305}
  task_15: {agent: agent_5, tick: 404}
  task_16: {agent: agent_4, tick: 348}
  task_17: {agent: agent_0, tick: 382}
  task_18: {agent: agent_4, tick: 584}
  task_19: {agent: agent_8, tick: 327}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_4, tick: 737}
  task_22: {agent: agent_9, tick: 773}
  task_23: {agent: agent_7, tick: 510}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_5, tick: 438}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 218}
  task_28: {agent: agent_2, tick: 771}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_4, tick: 767}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_8, tick: 233}
  task_33: {agent: agent_2, tick: 660}
  task_34: {agent: agent_5, tick: 718}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_5, tick: 807}
  task_37: {agent: agent_9, tick: 525}
  task_38: {agent: agent_6, tick: 238}
  task_39: {agent: agent_2, tick: 578}
  task_40: {agent: agent_2, tick: 380}
  task_41: {agent: agent_1, tick: 354}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 310}
  task_44: {agent: agent_8, tick: 712}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 485}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_4, tick: 780}
  task_49: {agent: agent_5, tick: 506}
  task_50: {agent: agent_5, tick: 541}
  task_51: {agent: agent_4, tick: 186}
  task_52: {agent: agent_9, tick: 485}
  task_53: {agent: agent_9, tick: 706}
  task_54: {agent: agent_7, tick: 245}
  task_55: {agent: agent_4, tick: 440}
  task_56: {agent: agent_4, tick: 682}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_2, tick: 445}
  task_60: {agent: agent_9, tick: 445}
  task_61: {agent: agent_9, tick: 343}
  task_62: {agent: agent_1, tick: 600}
  task_63: {agent: agent_7, tick: 638}
  task_64: {agent: agent_5, tick: 630}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_1, tick: 329}
  task_67: {agent: agent_0, tick: 245}
  task_68: {agent: agent_7, tick: 418}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 266}
  task_71: {agent: agent_0, tick: 706}
  task_72: {agent: agent_7, tick: 348}
  task_73: {agent: agent_9, tick: 651}
  task_74: {agent: agent_4, tick: 506}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 252}
  task_77: {agent: agent_2, tick: 722}
  task_78: {agent: agent_2, tick: 526}
  task_79: {agent: agent_4, tick: 373}
  task_80: {agent: agent_8, tick: 414}
  task_81: {agent: agent_8, tick: 434}
  task_82: {agent: agent_5, tick: 291}
  task_83: {agent: agent_0, tick: 325}
  task_84: {agent: agent_5, tick: 356}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_8, tick: 489}
  task_87: {agent: agent_1, tick: 688}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_2, tick: 322}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 577}
  task_92: {agent: agent_0, tick: 302}
  task_93: {agent: agent_2, tick: 225}
  task_94: {agent: agent_5, tick: 672}
  task_95: {agent: agent_8, tick: 520}
  task_96: {agent: agent_9, tick: 579}
  task_97: {agent: agent_1, tick: 221}
  task_98: {agent: agent_5, tick: 234}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.332023469
