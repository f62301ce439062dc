mission: problem_2
approach: planner
seed: 122006
makespan_ticks: 767
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 297, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 532, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 327}
  task_1: {agent: agent_7, tick: 155}
  task_2: {agent: agent_3, tick: 713}
  task_3: {agent: agent_4, tick: 764}
  task_4: {agent: agent_8, tick: 285}
  task_5: {agent: agent_3, tick: 677}
  task_6: {agent: agent_1, tick: 75}
  task_7: {agent: agent_7, tick: 402}
  task_8: {agent: agent_0, tick: 761}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 169}
  task_11: {agent: agent_5, tick: 612}
  task_12: {agent: agent_0, tick: 104}
  task_13: {agent: agent_3, tick: 761}
  task_14: {agent: agent_2, tick: 651}
  task_15: {agent: agent_4, tick: 517}
  task_16: {agent: agent_8, tick: 253}
  task_17: {agent: agent_1, tick: 475}
  task_18: {agent: agent_8, tick: 443}
  task_19: {agent: agent_8, tick: 741}
  task_20: {agent: agent_4, tick: 723}
  task_21: {agent: agent_3, tick: 201}
  task_22: {agent: agent_0, tick: 294}
  task_23: {agent: agent_7, tick: 589}
  task_24: {agent: agent_7, tick: 663}
  task_25: {agent: agent_4, tick: 557}
  task_26: {agent: agent_6, tick: 265}
  task_27: {agent: agent_4, tick: 571}
  task_28: {agent: agent_2, tick: 766}
  task_29: {agent: agent_8, tick: 125}
  task_30: {agent: agent_2, tick: 401}
  task_31: {agent: agent_0, tick: 424}
  task_32: {agent: agent_8, tick: 318}
  task_33: {agent: agent_5, tick: 448}
  task_34: {agent: agent_8, tick: 516}
  task_35: {agent: agent_5, tick: 294}
  task_36: {agent: agent_8, tick: 473}
  task_37: {agent: agent_3, tick: 418}
  task_38: {agent: agent_6, tick: 346}
  task_39: {agent: agent_6, tick: 138}
  task_40: {agent: agent_3, tick: 580}
  task_41: {agent: agent_8, tick: 759}
  task_42: {agent: agent_2, tick: 518}
  task_43: {agent: agent_1, tick: 648}
  task_44: {agent: agent_5, tick: 62}
  task_45: {agent: agent_8, tick: 658}
  task_46: {agent: agent_7, tick: 764}
  task_47: {agent: agent_6, tick: 89}
  task_48: {agent: agent_0, tick: 597}
  task_49: {agent: agent_5, tick: 725}
  task_50: {agent: agent_5, tick: 759}
  task_51: {agent: agent_0, tick: 472}
  task_52: {agent: agent_8, tick: 195}
  task_53: {agent: agent_3, tick: 84}
  task_54: {agent: agent_0, tick: 59}
  task_55: {agent: agent_5, tick: 263}
  task_56: {agent: agent_3, tick: 146}
  task_57: {agent: agent_3, tick: 508}
  task_58: {agent: agent_5, tick: 200}
  task_59: {agent: agent_5, tick: 149}
  task_60: {agent: agent_0, tick: 378}
  task_61: {agent: agent_9, tick: 159}
  task_62: {agent: agent_1, tick: 572}
  task_63: {agent: agent_1, tick: 402}
  task_64: {agent: agent_2, tick: 279}
  task_65: {agent: agent_6, tick: 405}
  task_66: {agent: agent_7, tick: 370}
  task_67: {agent: agent_1, tick: 531}
  task_68: {agent: agent_7, tick: 735}
  task_69: {agent: agent_4, tick: 448}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_4, tick: 624}
  task_72: {agent: agent_7, tick: 209}
  task_73: {agent: agent_3, tick: 477}
  task_74: {agent: agent_5, tick: 349}
  task_75: {agent: agent_3, tick: 67}
  task_76: {agent: agent_5, tick: 528}
  task_77: {agent: agent_2, tick: 716}
  task_78: {agent: agent_6, tick: 217}
  task_79: {agent: agent_8, tick: 169}
  task_80: {agent: agent_4, tick: 245}
  task_81: {agent: agent_4, tick: 264}
  task_82: {agent: agent_2, tick: 577}
  task_83: {agent: agent_9, tick: 79}
  task_84: {agent: agent_2, tick: 156}
  task_85: {agent: agent_0, tick: 235}
  task_86: {agent: agent_4, tick: 138}
  task_87: {agent: agent_1, tick: 278}
  task_88: {agent: agent_4, tick: 387}
  task_89: {agent: agent_6, tick: 474}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 670}
  task_92: {agent: agent_9, tick: 218}
  task_93: {agent: agent_2, tick: 214}
  task_94: {agent: agent_2, tick: 350}
  task_95: {agent: agent_4, tick: 170}
  task_96: {agent: agent_7, tick: 288}
  task_97: {agent: agent_7, tick: 521}
  task_98: {agent: agent_8, tick: 55}
  task_99: {agent: agent_4, tick: 105}
wall_time_s: 0.344200461
