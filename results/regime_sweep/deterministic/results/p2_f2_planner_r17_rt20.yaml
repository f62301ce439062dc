mission: problem_2
approach: planner
seed: 122017
makespan_ticks: 792
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 258, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 438, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 767}
  task_1: {agent: agent_7, tick: 616}
  task_2: {agent: agent_6, tick: 419}
  task_3: {agent: agent_3, tick: 551}
  task_4: {agent: agent_7, tick: 61}
  task_5: {agent: agent_5, tick: 671}
  task_6: {agent: agent_1, tick: 189}
  task_7: {agent: agent_8, tick: 29}
  task_8: {agent: agent_9, tick: 201}
  task_9: {agent: agent_7, tick: 362}
  task_10: {agent: agent_7, tick: 313}
  task_11: {agent: agent_5, tick: 82}
  task_12: {agent: agent_6, tick: 128}
  task_13: {agent: agent_9, tick: 293}
  task_14: {agent: agent_4, tick: 255}
  task_15: {agent: agent_4, tick: 706}
  task_16: {agent: agent_3, tick: 595}
  task_17: {agent: agent_1, tick: 644}
  task_18: {agent: agent_8, tick: 660}
  task_19: {agent: agent_4, tick: 96}
  task_20: {agent: agent_0, tick: 183}
  task_21: {agent: agent_5, tick: 789}
  task_22: {agent: agent_0, tick: 747}
  task_23: {agent: agent_1, tick: 510}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_4, tick: 602}
  task_26: {agent: agent_0, tick: 583}
  task_27: {agent: agent_3, tick: 243}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_6, tick: 701}
  task_30: {agent: agent_5, tick: 169}
  task_31: {agent: agent_0, tick: 410}
  task_32: {agent: agent_8, tick: 192}
  task_33: {agent: agent_3, tick: 662}
  task_34: {agent: agent_5, tick: 714}
  task_35: {agent: agent_8, tick: 409}
  task_36: {agent: agent_8, tick: 599}
  task_37: {agent: agent_0, tick: 233}
  task_38: {agent: agent_6, tick: 596}
  task_39: {agent: agent_5, tick: 399}
  task_40: {agent: agent_6, tick: 239}
  task_41: {agent: agent_7, tick: 162}
  task_42: {agent: agent_2, tick: 229}
  task_43: {agent: agent_0, tick: 52}
  task_44: {agent: agent_5, tick: 430}
  task_45: {agent: agent_0, tick: 105}
  task_46: {agent: agent_1, tick: 124}
  task_47: {agent: agent_3, tick: 791}
  task_48: {agent: agent_3, tick: 54}
  task_49: {agent: agent_8, tick: 155}
  task_50: {agent: agent_3, tick: 100}
  task_51: {agent: agent_0, tick: 499}
  task_52: {agent: agent_0, tick: 525}
  task_53: {agent: agent_8, tick: 431}
  task_54: {agent: agent_1, tick: 780}
  task_55: {agent: agent_5, tick: 592}
  task_56: {agent: agent_5, tick: 129}
  task_57: {agent: agent_6, tick: 302}
  task_58: {agent: agent_5, tick: 528}
  task_59: {agent: agent_6, tick: 206}
  task_60: {agent: agent_9, tick: 359}
  task_61: {agent: agent_9, tick: 147}
  task_62: {agent: agent_7, tick: 477}
  task_63: {agent: agent_7, tick: 566}
  task_64: {agent: agent_6, tick: 503}
  task_65: {agent: agent_4, tick: 483}
  task_66: {agent: agent_7, tick: 28}
  task_67: {agent: agent_7, tick: 688}
  task_68: {agent: agent_1, tick: 349}
  task_69: {agent: agent_8, tick: 307}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_8, tick: 237}
  task_72: {agent: agent_8, tick: 331}
  task_73: {agent: agent_0, tick: 641}
  task_74: {agent: agent_8, tick: 516}
  task_75: {agent: agent_8, tick: 556}
  task_76: {agent: agent_3, tick: 357}
  task_77: {agent: agent_3, tick: 724}
  task_78: {agent: agent_5, tick: 346}
  task_79: {agent: agent_8, tick: 360}
  task_80: {agent: agent_4, tick: 406}
  task_81: {agent: agent_6, tick: 745}
  task_82: {agent: agent_4, tick: 666}
  task_83: {agent: agent_3, tick: 286}
  task_84: {agent: agent_2, tick: 156}
  task_85: {agent: agent_0, tick: 373}
  task_86: {agent: agent_4, tick: 201}
  task_87: {agent: agent_7, tick: 115}
  task_88: {agent: agent_6, tick: 789}
  task_89: {agent: agent_6, tick: 652}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_8, tick: 766}
  task_92: {agent: agent_3, tick: 224}
  task_93: {agent: agent_3, tick: 145}
  task_94: {agent: agent_6, tick: 379}
  task_95: {agent: agent_4, tick: 331}
  task_96: {agent: agent_1, tick: 737}
  task_97: {agent: agent_1, tick: 543}
  task_98: {agent: agent_4, tick: 542}
  task_99: {agent: agent_4, tick: 168}
wall_time_s: 0.319822722
