mission: problem_2
approach: planner
seed: 122021
makespan_ticks: 838
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 160, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 591, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_1, tick: 580}
  task_2: {agent: agent_4, tick: 532}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_9, tick: 730}
  task_5: {agent: agent_2, tick: 538}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_0, tick: 223}
  task_10: {agent: agent_1, tick: 671}
  task_11: {agent: agent_4, tick: 499}
  task_12: {agent: agent_4, tick: 830}
  task_13: {agent: agent_9, tick: 337}
  task_14: {agent: agent_6, tick: 310}
  task_15: {agent: agent_4, tick: 272}
  task_16: {agent: agent_8, tick: 727}
  task_17: {agent: agent_9, tick: 455}
  task_18: {agent: agent_0, tick: 578}
  task_19: {agent: agent_5, tick: 683}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_8, tick: 366}
  task_22: {agent: agent_8, tick: 471}
  task_23: {agent: agent_1, tick: 415}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_2, tick: 765}
  task_29: {agent: agent_6, tick: 371}
  task_30: {agent: agent_2, tick: 405}
  task_31: {agent: agent_8, tick: 398}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_2, tick: 653}
  task_34: {agent: agent_4, tick: 638}
  task_35: {agent: agent_5, tick: 437}
  task_36: {agent: agent_4, tick: 575}
  task_37: {agent: agent_6, tick: 734}
  task_38: {agent: agent_2, tick: 806}
  task_39: {agent: agent_6, tick: 530}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_9, tick: 198}
  task_42: {agent: agent_2, tick: 275}
  task_43: {agent: agent_7, tick: 301}
  task_44: {agent: agent_4, tick: 782}
  task_45: {agent: agent_8, tick: 835}
  task_46: {agent: agent_7, tick: 198}
  task_47: {agent: agent_6, tick: 808}
  task_48: {agent: agent_8, tick: 303}
  task_49: {agent: agent_4, tick: 353}
  task_50: {agent: agent_8, tick: 625}
  task_51: {agent: agent_0, tick: 411}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_8, tick: 497}
  task_54: {agent: agent_7, tick: 348}
  task_55: {agent: agent_5, tick: 406}
  task_56: {agent: agent_4, tick: 448}
  task_57: {agent: agent_6, tick: 702}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_5, tick: 837}
  task_60: {agent: agent_6, tick: 247}
  task_61: {agent: agent_9, tick: 826}
  task_62: {agent: agent_1, tick: 263}
  task_63: {agent: agent_7, tick: 823}
  task_64: {agent: agent_5, tick: 533}
  task_65: {agent: agent_5, tick: 228}
  task_66: {agent: agent_1, tick: 518}
  task_67: {agent: agent_7, tick: 748}
  task_68: {agent: agent_0, tick: 299}
  task_69: {agent: agent_8, tick: 251}
  task_70: {agent: agent_2, tick: 834}
  task_71: {agent: agent_9, tick: 282}
  task_72: {agent: agent_7, tick: 684}
  task_73: {agent: agent_4, tick: 739}
  task_74: {agent: agent_5, tick: 489}
  task_75: {agent: agent_8, tick: 533}
  task_76: {agent: agent_8, tick: 218}
  task_77: {agent: agent_2, tick: 715}
  task_78: {agent: agent_6, tick: 657}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 671}
  task_82: {agent: agent_2, tick: 210}
  task_83: {agent: agent_9, tick: 398}
  task_84: {agent: agent_2, tick: 339}
  task_85: {agent: agent_0, tick: 513}
  task_86: {agent: agent_8, tick: 783}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_6, tick: 434}
  task_89: {agent: agent_5, tick: 741}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 368}
  task_92: {agent: agent_4, tick: 242}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 476}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_9, tick: 548}
  task_97: {agent: agent_7, tick: 444}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_5, tick: 300}
wall_time_s: 0.345945926
