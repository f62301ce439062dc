mission: problem_2
approach: planner
seed: 122010
makespan_ticks: 934
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 234, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 679, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 501}
  task_1: {agent: agent_5, tick: 599}
  task_2: {agent: agent_4, tick: 926}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 640}
  task_5: {agent: agent_2, tick: 618}
  task_6: {agent: agent_1, tick: 162}
  task_7: {agent: agent_0, tick: 841}
  task_8: {agent: agent_0, tick: 565}
  task_9: {agent: agent_0, tick: 500}
  task_10: {agent: agent_7, tick: 933}
  task_11: {agent: agent_5, tick: 453}
  task_12: {agent: agent_9, tick: 499}
  task_13: {agent: agent_3, tick: 641}
  task_14: {agent: agent_5, tick: 77}
  task_15: {agent: agent_5, tick: 841}
  task_16: {agent: agent_4, tick: 603}
  task_17: {agent: agent_7, tick: 680}
  task_18: {agent: agent_0, tick: 234}
  task_19: {agent: agent_8, tick: 150}
  task_20: {agent: agent_0, tick: 79}
  task_21: {agent: agent_5, tick: 554}
  task_22: {agent: agent_0, tick: 390}
  task_23: {agent: agent_7, tick: 221}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_5, tick: 656}
  task_26: {agent: agent_6, tick: 206}
  task_27: {agent: agent_8, tick: 429}
  task_28: {agent: agent_4, tick: 660}
  task_29: {agent: agent_0, tick: 900}
  task_30: {agent: agent_3, tick: 100}
  task_31: {agent: agent_7, tick: 144}
  task_32: {agent: agent_8, tick: 368}
  task_33: {agent: agent_6, tick: 385}
  task_34: {agent: agent_3, tick: 178}
  task_35: {agent: agent_4, tick: 877}
  task_36: {agent: agent_5, tick: 373}
  task_37: {agent: agent_9, tick: 585}
  task_38: {agent: agent_6, tick: 852}
  task_39: {agent: agent_2, tick: 843}
  task_40: {agent: agent_6, tick: 525}
  task_41: {agent: agent_8, tick: 851}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 591}
  task_44: {agent: agent_3, tick: 898}
  task_45: {agent: agent_4, tick: 197}
  task_46: {agent: agent_0, tick: 145}
  task_47: {agent: agent_4, tick: 457}
  task_48: {agent: agent_3, tick: 76}
  task_49: {agent: agent_5, tick: 922}
  task_50: {agent: agent_8, tick: 408}
  task_51: {agent: agent_3, tick: 471}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_3, tick: 197}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 157}
  task_56: {agent: agent_5, tick: 499}
  task_57: {agent: agent_4, tick: 829}
  task_58: {agent: agent_4, tick: 542}
  task_59: {agent: agent_6, tick: 158}
  task_60: {agent: agent_3, tick: 526}
  task_61: {agent: agent_0, tick: 616}
  task_62: {agent: agent_8, tick: 626}
  task_63: {agent: agent_7, tick: 483}
  task_64: {agent: agent_2, tick: 514}
  task_65: {agent: agent_2, tick: 393}
  task_66: {agent: agent_8, tick: 887}
  task_67: {agent: agent_8, tick: 659}
  task_68: {agent: agent_7, tick: 394}
  task_69: {agent: agent_3, tick: 574}
  task_70: {agent: agent_4, tick: 143}
  task_71: {agent: agent_9, tick: 159}
  task_72: {agent: agent_0, tick: 929}
  task_73: {agent: agent_9, tick: 644}
  task_74: {agent: agent_5, tick: 224}
  task_75: {agent: agent_3, tick: 817}
  task_76: {agent: agent_8, tick: 229}
  task_77: {agent: agent_6, tick: 77}
  task_78: {agent: agent_6, tick: 470}
  task_79: {agent: agent_3, tick: 446}
  task_80: {agent: agent_8, tick: 581}
  task_81: {agent: agent_8, tick: 929}
  task_82: {agent: agent_2, tick: 203}
  task_83: {agent: agent_9, tick: 103}
  task_84: {agent: agent_6, tick: 624}
  task_85: {agent: agent_9, tick: 388}
  task_86: {agent: agent_4, tick: 125}
  task_87: {agent: agent_7, tick: 830}
  task_88: {agent: agent_6, tick: 920}
  task_89: {agent: agent_4, tick: 76}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_3, tick: 393}
  task_92: {agent: agent_0, tick: 676}
  task_93: {agent: agent_3, tick: 65}
  task_94: {agent: agent_2, tick: 556}
  task_95: {agent: agent_4, tick: 363}
  task_96: {agent: agent_9, tick: 545}
  task_97: {agent: agent_5, tick: 399}
  task_98: {agent: agent_8, tick: 819}
  task_99: {agent: agent_8, tick: 74}
wall_time_s: 0.390256562
