mission: problem_2
approach: planner
seed: 123004
makespan_ticks: 936
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 193, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 581, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 765, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 546}
  task_1: {agent: agent_7, tick: 580}
  task_2: {agent: agent_6, tick: 353}
  task_3: {agent: agent_6, tick: 513}
  task_4: {agent: agent_1, tick: 422}
  task_5: {agent: agent_3, tick: 282}
  task_6: {agent: agent_7, tick: 319}
  task_7: {agent: agent_7, tick: 696}
  task_8: {agent: agent_9, tick: 286}
  task_9: {agent: agent_7, tick: 529}
  task_10: {agent: agent_9, tick: 326}
  task_11: {agent: agent_4, tick: 334}
  task_12: {agent: agent_0, tick: 679}
  task_13: {agent: agent_9, tick: 665}
  task_14: {agent: agent_6, tick: 547}
  task_15: {agent: agent_3, tick: 879}
  task_16: {agent: agent_5, tick: 56}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_0, tick: 862}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 91}
  task_21: {agent: agent_4, tick: 277}
  task_22: {agent: agent_0, tick: 452}
  task_23: {agent: agent_7, tick: 419}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_4, tick: 495}
  task_26: {agent: agent_0, tick: 274}
  task_27: {agent: agent_3, tick: 899}
  task_28: {agent: agent_3, tick: 460}
  task_29: {agent: agent_8, tick: 458}
  task_30: {agent: agent_4, tick: 420}
  task_31: {agent: agent_0, tick: 893}
  task_32: {agent: agent_3, tick: 831}
  task_33: {agent: agent_6, tick: 672}
  task_34: {agent: agent_4, tick: 909}
  task_35: {agent: agent_4, tick: 97}
  task_36: {agent: agent_4, tick: 866}
  task_37: {agent: agent_0, tick: 134}
  task_38: {agent: agent_2, tick: 507}
  task_39: {agent: agent_2, tick: 754}
  task_40: {agent: agent_6, tick: 467}
  task_41: {agent: agent_1, tick: 713}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 754}
  task_44: {agent: agent_3, tick: 570}
  task_45: {agent: agent_6, tick: 759}
  task_46: {agent: agent_1, tick: 507}
  task_47: {agent: agent_0, tick: 88}
  task_48: {agent: agent_4, tick: 433}
  task_49: {agent: agent_4, tick: 700}
  task_50: {agent: agent_4, tick: 734}
  task_51: {agent: agent_9, tick: 543}
  task_52: {agent: agent_6, tick: 432}
  task_53: {agent: agent_3, tick: 84}
  task_54: {agent: agent_7, tick: 184}
  task_55: {agent: agent_3, tick: 360}
  task_56: {agent: agent_4, tick: 380}
  task_57: {agent: agent_6, tick: 935}
  task_58: {agent: agent_8, tick: 352}
  task_59: {agent: agent_6, tick: 904}
  task_60: {agent: agent_0, tick: 360}
  task_61: {agent: agent_9, tick: 194}
  task_62: {agent: agent_1, tick: 341}
  task_63: {agent: agent_1, tick: 276}
  task_64: {agent: agent_4, tick: 146}
  task_65: {agent: agent_2, tick: 391}
  task_66: {agent: agent_1, tick: 873}
  task_67: {agent: agent_1, tick: 374}
  task_68: {agent: agent_1, tick: 478}
  task_69: {agent: agent_8, tick: 402}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 489}
  task_72: {agent: agent_1, tick: 102}
  task_73: {agent: agent_0, tick: 193}
  task_74: {agent: agent_3, tick: 140}
  task_75: {agent: agent_3, tick: 67}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 518}
  task_78: {agent: agent_2, tick: 701}
  task_79: {agent: agent_3, tick: 393}
  task_80: {agent: agent_8, tick: 169}
  task_81: {agent: agent_8, tick: 106}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_9, tick: 114}
  task_84: {agent: agent_2, tick: 331}
  task_85: {agent: agent_0, tick: 513}
  task_86: {agent: agent_5, tick: 112}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_2, tick: 440}
  task_89: {agent: agent_6, tick: 145}
  task_90: {agent: agent_4, tick: 565}
  task_91: {agent: agent_9, tick: 429}
  task_92: {agent: agent_9, tick: 760}
  task_93: {agent: agent_6, tick: 291}
  task_94: {agent: agent_3, tick: 180}
  task_95: {agent: agent_8, tick: 497}
  task_96: {agent: agent_7, tick: 890}
  task_97: {agent: agent_1, tick: 562}
  task_98: {agent: agent_3, tick: 745}
  task_99: {agent: agent_5, tick: 171}
wall_time_s: 0.415382159
