mission: problem_2
approach: planner
seed: 122021
makespan_ticks: 825
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 160, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 492, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_1, tick: 423}
  task_2: {agent: agent_3, tick: 469}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_9, tick: 581}
  task_5: {agent: agent_3, tick: 375}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_5, tick: 782}
  task_10: {agent: agent_1, tick: 810}
  task_11: {agent: agent_8, tick: 637}
  task_12: {agent: agent_0, tick: 660}
  task_13: {agent: agent_9, tick: 758}
  task_14: {agent: agent_2, tick: 293}
  task_15: {agent: agent_5, tick: 377}
  task_16: {agent: agent_4, tick: 288}
  task_17: {agent: agent_7, tick: 616}
  task_18: {agent: agent_3, tick: 442}
  task_19: {agent: agent_3, tick: 744}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_5, tick: 654}
  task_22: {agent: agent_8, tick: 484}
  task_23: {agent: agent_7, tick: 462}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_6, tick: 603}
  task_29: {agent: agent_6, tick: 672}
  task_30: {agent: agent_5, tick: 595}
  task_31: {agent: agent_1, tick: 347}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_2, tick: 441}
  task_34: {agent: agent_4, tick: 824}
  task_35: {agent: agent_8, tick: 718}
  task_36: {agent: agent_8, tick: 587}
  task_37: {agent: agent_0, tick: 691}
  task_38: {agent: agent_4, tick: 686}
  task_39: {agent: agent_2, tick: 612}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_0, tick: 445}
  task_42: {agent: agent_5, tick: 340}
  task_43: {agent: agent_7, tick: 721}
  task_44: {agent: agent_4, tick: 453}
  task_45: {agent: agent_6, tick: 814}
  task_46: {agent: agent_1, tick: 391}
  task_47: {agent: agent_9, tick: 357}
  task_48: {agent: agent_9, tick: 777}
  task_49: {agent: agent_5, tick: 458}
  task_50: {agent: agent_5, tick: 492}
  task_51: {agent: agent_0, tick: 785}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_9, tick: 714}
  task_54: {agent: agent_7, tick: 768}
  task_55: {agent: agent_3, tick: 634}
  task_56: {agent: agent_5, tick: 698}
  task_57: {agent: agent_4, tick: 342}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_2, tick: 377}
  task_60: {agent: agent_6, tick: 336}
  task_61: {agent: agent_0, tick: 265}
  task_62: {agent: agent_7, tick: 310}
  task_63: {agent: agent_1, tick: 749}
  task_64: {agent: agent_6, tick: 277}
  task_65: {agent: agent_6, tick: 718}
  task_66: {agent: agent_7, tick: 662}
  task_67: {agent: agent_0, tick: 488}
  task_68: {agent: agent_1, tick: 660}
  task_69: {agent: agent_8, tick: 251}
  task_70: {agent: agent_6, tick: 759}
  task_71: {agent: agent_0, tick: 389}
  task_72: {agent: agent_1, tick: 590}
  task_73: {agent: agent_0, tick: 750}
  task_74: {agent: agent_8, tick: 697}
  task_75: {agent: agent_4, tick: 775}
  task_76: {agent: agent_8, tick: 311}
  task_77: {agent: agent_4, tick: 642}
  task_78: {agent: agent_4, tick: 418}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 250}
  task_82: {agent: agent_5, tick: 275}
  task_83: {agent: agent_6, tick: 387}
  task_84: {agent: agent_2, tick: 742}
  task_85: {agent: agent_8, tick: 426}
  task_86: {agent: agent_8, tick: 817}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_2, tick: 823}
  task_89: {agent: agent_6, tick: 463}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 662}
  task_92: {agent: agent_0, tick: 325}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_3, tick: 313}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_9, tick: 410}
  task_97: {agent: agent_1, tick: 314}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_3, tick: 817}
wall_time_s: 0.360148768
