mission: problem_2
approach: adaptive
seed: 122027
makespan_ticks: 846
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 157, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 317, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 1, agents: 1}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 578}
  task_1: {agent: agent_0, tick: 524}
  task_2: {agent: agent_5, tick: 845}
  task_3: {agent: agent_2, tick: 830}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_5, tick: 781}
  task_6: {agent: agent_0, tick: 648}
  task_7: {agent: agent_1, tick: 569}
  task_8: {agent: agent_9, tick: 299}
  task_9: {agent: agent_7, tick: 710}
  task_10: {agent: agent_1, tick: 469}
  task_11: {agent: agent_4, tick: 643}
  task_12: {agent: agent_8, tick: 683}
  task_13: {agent: agent_0, tick: 453}
  task_14: {agent: agent_4, tick: 313}
  task_15: {agent: agent_5, tick: 412}
  task_16: {agent: agent_4, tick: 356}
  task_17: {agent: agent_0, tick: 390}
  task_18: {agent: agent_4, tick: 592}
  task_19: {agent: agent_8, tick: 335}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_4, tick: 745}
  task_22: {agent: agent_9, tick: 781}
  task_23: {agent: agent_7, tick: 518}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_5, tick: 446}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 226}
  task_28: {agent: agent_2, tick: 779}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_4, tick: 775}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_8, tick: 241}
  task_33: {agent: agent_2, tick: 668}
  task_34: {agent: agent_5, tick: 726}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_5, tick: 815}
  task_37: {agent: agent_9, tick: 533}
  task_38: {agent: agent_6, tick: 246}
  task_39: {agent: agent_2, tick: 586}
  task_40: {agent: agent_2, tick: 388}
  task_41: {agent: agent_1, tick: 362}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 318}
  task_44: {agent: agent_8, tick: 720}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 493}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_4, tick: 788}
  task_49: {agent: agent_5, tick: 514}
  task_50: {agent: agent_5, tick: 549}
  task_51: {agent: agent_4, tick: 194}
  task_52: {agent: agent_9, tick: 493}
  task_53: {agent: agent_9, tick: 714}
  task_54: {agent: agent_7, tick: 253}
  task_55: {agent: agent_4, tick: 448}
  task_56: {agent: agent_4, tick: 690}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_2, tick: 453}
  task_60: {agent: agent_9, tick: 453}
  task_61: {agent: agent_9, tick: 351}
  task_62: {agent: agent_1, tick: 608}
  task_63: {agent: agent_7, tick: 646}
  task_64: {agent: agent_5, tick: 638}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_1, tick: 337}
  task_67: {agent: agent_0, tick: 253}
  task_68: {agent: agent_7, tick: 426}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 274}
  task_71: {agent: agent_0, tick: 714}
  task_72: {agent: agent_7, tick: 356}
  task_73: {agent: agent_9, tick: 659}
  task_74: {agent: agent_4, tick: 514}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 260}
  task_77: {agent: agent_2, tick: 730}
  task_78: {agent: agent_2, tick: 534}
  task_79: {agent: agent_4, tick: 381}
  task_80: {agent: agent_8, tick: 422}
  task_81: {agent: agent_8, tick: 442}
  task_82: {agent: agent_5, tick: 299}
  task_83: {agent: agent_0, tick: 333}
  task_84: {agent: agent_5, tick: 364}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_8, tick: 497}
  task_87: {agent: agent_1, tick: 696}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_2, tick: 330}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 585}
  task_92: {agent: agent_0, tick: 310}
  task_93: {agent: agent_2, tick: 233}
  task_94: {agent: agent_5, tick: 680}
  task_95: {agent: agent_8, tick: 528}
  task_96: {agent: agent_9, tick: 587}
  task_97: {agent: agent_1, tick: 229}
  task_98: {agent: agent_5, tick: 242}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.216590658
