mission: problem_2
approach: planner
seed: 122006
makespan_ticks: 765
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 297, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_5, tick: 526, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 516}
  task_1: {agent: agent_7, tick: 155}
  task_2: {agent: agent_6, tick: 617}
  task_3: {agent: agent_5, tick: 704}
  task_4: {agent: agent_8, tick: 285}
  task_5: {agent: agent_6, tick: 689}
  task_6: {agent: agent_1, tick: 75}
  task_7: {agent: agent_7, tick: 666}
  task_8: {agent: agent_9, tick: 688}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 169}
  task_11: {agent: agent_4, tick: 731}
  task_12: {agent: agent_0, tick: 104}
  task_13: {agent: agent_4, tick: 763}
  task_14: {agent: agent_3, tick: 628}
  task_15: {agent: agent_8, tick: 401}
  task_16: {agent: agent_8, tick: 253}
  task_17: {agent: agent_1, tick: 393}
  task_18: {agent: agent_0, tick: 397}
  task_19: {agent: agent_8, tick: 673}
  task_20: {agent: agent_9, tick: 390}
  task_21: {agent: agent_3, tick: 201}
  task_22: {agent: agent_0, tick: 294}
  task_23: {agent: agent_0, tick: 463}
  task_24: {agent: agent_7, tick: 437}
  task_25: {agent: agent_2, tick: 464}
  task_26: {agent: agent_6, tick: 265}
  task_27: {agent: agent_3, tick: 445}
  task_28: {agent: agent_6, tick: 436}
  task_29: {agent: agent_8, tick: 125}
  task_30: {agent: agent_2, tick: 398}
  task_31: {agent: agent_1, tick: 466}
  task_32: {agent: agent_8, tick: 353}
  task_33: {agent: agent_5, tick: 462}
  task_34: {agent: agent_3, tick: 764}
  task_35: {agent: agent_5, tick: 294}
  task_36: {agent: agent_3, tick: 721}
  task_37: {agent: agent_6, tick: 763}
  task_38: {agent: agent_6, tick: 478}
  task_39: {agent: agent_6, tick: 138}
  task_40: {agent: agent_5, tick: 402}
  task_41: {agent: agent_7, tick: 526}
  task_42: {agent: agent_4, tick: 425}
  task_43: {agent: agent_7, tick: 629}
  task_44: {agent: agent_5, tick: 62}
  task_45: {agent: agent_9, tick: 463}
  task_46: {agent: agent_1, tick: 690}
  task_47: {agent: agent_6, tick: 89}
  task_48: {agent: agent_9, tick: 735}
  task_49: {agent: agent_3, tick: 389}
  task_50: {agent: agent_3, tick: 423}
  task_51: {agent: agent_0, tick: 506}
  task_52: {agent: agent_8, tick: 195}
  task_53: {agent: agent_3, tick: 84}
  task_54: {agent: agent_0, tick: 59}
  task_55: {agent: agent_5, tick: 263}
  task_56: {agent: agent_3, tick: 146}
  task_57: {agent: agent_5, tick: 503}
  task_58: {agent: agent_5, tick: 200}
  task_59: {agent: agent_5, tick: 149}
  task_60: {agent: agent_0, tick: 751}
  task_61: {agent: agent_9, tick: 159}
  task_62: {agent: agent_8, tick: 710}
  task_63: {agent: agent_1, tick: 616}
  task_64: {agent: agent_2, tick: 279}
  task_65: {agent: agent_2, tick: 622}
  task_66: {agent: agent_7, tick: 704}
  task_67: {agent: agent_8, tick: 744}
  task_68: {agent: agent_0, tick: 701}
  task_69: {agent: agent_4, tick: 475}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 607}
  task_72: {agent: agent_7, tick: 209}
  task_73: {agent: agent_0, tick: 621}
  task_74: {agent: agent_5, tick: 630}
  task_75: {agent: agent_3, tick: 67}
  task_76: {agent: agent_4, tick: 609}
  task_77: {agent: agent_6, tick: 386}
  task_78: {agent: agent_6, tick: 217}
  task_79: {agent: agent_8, tick: 169}
  task_80: {agent: agent_4, tick: 245}
  task_81: {agent: agent_4, tick: 264}
  task_82: {agent: agent_2, tick: 760}
  task_83: {agent: agent_9, tick: 79}
  task_84: {agent: agent_2, tick: 156}
  task_85: {agent: agent_0, tick: 235}
  task_86: {agent: agent_4, tick: 138}
  task_87: {agent: agent_1, tick: 278}
  task_88: {agent: agent_2, tick: 672}
  task_89: {agent: agent_5, tick: 764}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_8, tick: 498}
  task_92: {agent: agent_9, tick: 218}
  task_93: {agent: agent_2, tick: 214}
  task_94: {agent: agent_4, tick: 683}
  task_95: {agent: agent_4, tick: 170}
  task_96: {agent: agent_7, tick: 288}
  task_97: {agent: agent_1, tick: 745}
  task_98: {agent: agent_8, tick: 55}
  task_99: {agent: agent_4, tick: 105}
wall_time_s: 0.317696534
