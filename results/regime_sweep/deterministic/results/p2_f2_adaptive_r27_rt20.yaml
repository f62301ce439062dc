mission: problem_2
approach: adaptive
seed: 122027
makespan_ticks: 856
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 157, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 327, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 1, agents: 1}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 588}
  task_1: {agent: agent_0, tick: 534}
  task_2: {agent: agent_5, tick: 855}
  task_3: {agent: agent_2, tick: 840}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_5, tick: 791}
  task_6: {agent: agent_0, tick: 658}
  task_7: {agent: agent_1, tick: 579}
  task_8: {agent: agent_9, tick: 309}
  task_9: {agent: agent_7, tick: 720}
  task_10: {agent: agent_1, tick: 479}
  task_11: {agent: agent_4, tick: 653}
  task_12: {agent: agent_8, tick: 693}
  task_13: {agent: agent_0, tick: 463}
  task_14: {agent: agent_4, tick: 323}
  task_15: {agent: agent_5, tick: 422}
  task_16: {agent: agent_4, tick: 366}
  task_17: {agent: agent_0, tick: 400}
  task_18: {agent: agent_4, tick: 602}
  task_19: {agent: agent_8, tick: 345}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_4, tick: 755}
  task_22: {agent: agent_9, tick: 791}
  task_23: {agent: agent_7, tick: 528}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_5, tick: 456}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 236}
  task_28: {agent: agent_2, tick: 789}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_4, tick: 785}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_8, tick: 251}
  task_33: {agent: agent_2, tick: 678}
  task_34: {agent: agent_5, tick: 736}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_5, tick: 825}
  task_37: {agent: agent_9, tick: 543}
  task_38: {agent: agent_6, tick: 256}
  task_39: {agent: agent_2, tick: 596}
  task_40: {agent: agent_2, tick: 398}
  task_41: {agent: agent_1, tick: 372}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 328}
  task_44: {agent: agent_8, tick: 730}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 503}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_4, tick: 798}
  task_49: {agent: agent_5, tick: 524}
  task_50: {agent: agent_5, tick: 559}
  task_51: {agent: agent_4, tick: 204}
  task_52: {agent: agent_9, tick: 503}
  task_53: {agent: agent_9, tick: 724}
  task_54: {agent: agent_7, tick: 263}
  task_55: {agent: agent_4, tick: 458}
  task_56: {agent: agent_4, tick: 700}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_2, tick: 463}
  task_60: {agent: agent_9, tick: 463}
  task_61: {agent: agent_9, tick: 361}
  task_62: {agent: agent_1, tick: 618}
  task_63: {agent: agent_7, tick: 656}
  task_64: {agent: agent_5, tick: 648}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_1, tick: 347}
  task_67: {agent: agent_0, tick: 263}
  task_68: {agent: agent_7, tick: 436}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 284}
  task_71: {agent: agent_0, tick: 724}
  task_72: {agent: agent_7, tick: 366}
  task_73: {agent: agent_9, tick: 669}
  task_74: {agent: agent_4, tick: 524}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 270}
  task_77: {agent: agent_2, tick: 740}
  task_78: {agent: agent_2, tick: 544}
  task_79: {agent: agent_4, tick: 391}
  task_80: {agent: agent_8, tick: 432}
  task_81: {agent: agent_8, tick: 452}
  task_82: {agent: agent_5, tick: 309}
  task_83: {agent: agent_0, tick: 343}
  task_84: {agent: agent_5, tick: 374}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_8, tick: 507}
  task_87: {agent: agent_1, tick: 706}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_2, tick: 340}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 595}
  task_92: {agent: agent_0, tick: 320}
  task_93: {agent: agent_2, tick: 243}
  task_94: {agent: agent_5, tick: 690}
  task_95: {agent: agent_8, tick: 538}
  task_96: {agent: agent_9, tick: 597}
  task_97: {agent: agent_1, tick: 239}
  task_98: {agent: agent_5, tick: 252}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.22205141
