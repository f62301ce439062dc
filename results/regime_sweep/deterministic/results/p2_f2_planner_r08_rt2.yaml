mission: problem_2
approach: planner
seed: 122008
makespan_ticks: 789
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 428, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 374}
  task_1: {agent: agent_8, tick: 579}
  task_2: {agent: agent_6, tick: 386}
  task_3: {agent: agent_2, tick: 285}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_6, tick: 296}
  task_6: {agent: agent_7, tick: 263}
  task_7: {agent: agent_1, tick: 730}
  task_8: {agent: agent_0, tick: 638}
  task_9: {agent: agent_8, tick: 649}
  task_10: {agent: agent_7, tick: 527}
  task_11: {agent: agent_5, tick: 778}
  task_12: {agent: agent_8, tick: 390}
  task_13: {agent: agent_0, tick: 404}
  task_14: {agent: agent_2, tick: 249}
  task_15: {agent: agent_3, tick: 685}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_7, tick: 363}
  task_18: {agent: agent_0, tick: 359}
  task_19: {agent: agent_5, tick: 374}
  task_20: {agent: agent_8, tick: 325}
  task_21: {agent: agent_5, tick: 667}
  task_22: {agent: agent_6, tick: 355}
  task_23: {agent: agent_1, tick: 381}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_4, tick: 378}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_2, tick: 436}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_7, tick: 758}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_3, tick: 212}
  task_35: {agent: agent_3, tick: 243}
  task_36: {agent: agent_4, tick: 621}
  task_37: {agent: agent_8, tick: 421}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_5, tick: 484}
  task_40: {agent: agent_4, tick: 421}
  task_41: {agent: agent_0, tick: 720}
  task_42: {agent: agent_2, tick: 665}
  task_43: {agent: agent_1, tick: 549}
  task_44: {agent: agent_4, tick: 775}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 197}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_0, tick: 423}
  task_49: {agent: agent_8, tick: 706}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_0, tick: 209}
  task_52: {agent: agent_8, tick: 457}
  task_53: {agent: agent_6, tick: 239}
  task_54: {agent: agent_1, tick: 596}
  task_55: {agent: agent_4, tick: 494}
  task_56: {agent: agent_4, tick: 572}
  task_57: {agent: agent_3, tick: 788}
  task_58: {agent: agent_4, tick: 269}
  task_59: {agent: agent_4, tick: 330}
  task_60: {agent: agent_0, tick: 264}
  task_61: {agent: agent_0, tick: 583}
  task_62: {agent: agent_7, tick: 616}
  task_63: {agent: agent_1, tick: 243}
  task_64: {agent: agent_5, tick: 600}
  task_65: {agent: agent_5, tick: 172}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_7, tick: 419}
  task_68: {agent: agent_7, tick: 713}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 380}
  task_71: {agent: agent_8, tick: 779}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_8, tick: 536}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_2, tick: 493}
  task_78: {agent: agent_4, tick: 740}
  task_79: {agent: agent_3, tick: 290}
  task_80: {agent: agent_5, tick: 247}
  task_81: {agent: agent_8, tick: 210}
  task_82: {agent: agent_3, tick: 644}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_2, tick: 592}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_3, tick: 554}
  task_87: {agent: agent_7, tick: 318}
  task_88: {agent: agent_5, tick: 291}
  task_89: {agent: agent_2, tick: 346}
  task_90: {agent: agent_2, tick: 751}
  task_91: {agent: agent_0, tick: 496}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_5, tick: 729}
  task_95: {agent: agent_8, tick: 244}
  task_96: {agent: agent_1, tick: 652}
  task_97: {agent: agent_1, tick: 413}
  task_98: {agent: agent_3, tick: 423}
  task_99: {agent: agent_3, tick: 522}
wall_time_s: 0.40631686
