mission: problem_2
approach: planner
seed: 122001
makespan_ticks: 944
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 256, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 588, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 431}
  task_1: {agent: agent_7, tick: 549}
  task_2: {agent: agent_5, tick: 422}
  task_3: {agent: agent_2, tick: 827}
  task_4: {agent: agent_8, tick: 394}
  task_5: {agent: agent_2, tick: 504}
  task_6: {agent: agent_1, tick: 462}
  task_7: {agent: agent_1, tick: 195}
  task_8: {agent: agent_8, tick: 575}
  task_9: {agent: agent_1, tick: 914}
  task_10: {agent: agent_7, tick: 896}
  task_11: {agent: agent_3, tick: 483}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_9, tick: 892}
  task_14: {agent: agent_2, tick: 132}
  task_15: {agent: agent_3, tick: 828}
  task_16: {agent: agent_4, tick: 847}
  task_17: {agent: agent_1, tick: 513}
  task_18: {agent: agent_0, tick: 426}
  task_19: {agent: agent_4, tick: 244}
  task_20: {agent: agent_9, tick: 445}
  task_21: {agent: agent_3, tick: 546}
  task_22: {agent: agent_0, tick: 210}
  task_23: {agent: agent_7, tick: 488}
  task_24: {agent: agent_1, tick: 798}
  task_25: {agent: agent_3, tick: 126}
  task_26: {agent: agent_9, tick: 240}
  task_27: {agent: agent_4, tick: 749}
  task_28: {agent: agent_4, tick: 89}
  task_29: {agent: agent_8, tick: 459}
  task_30: {agent: agent_2, tick: 904}
  task_31: {agent: agent_7, tick: 228}
  task_32: {agent: agent_4, tick: 763}
  task_33: {agent: agent_5, tick: 920}
  task_34: {agent: agent_5, tick: 195}
  task_35: {agent: agent_5, tick: 42}
  task_36: {agent: agent_5, tick: 227}
  task_37: {agent: agent_9, tick: 582}
  task_38: {agent: agent_4, tick: 131}
  task_39: {agent: agent_5, tick: 838}
  task_40: {agent: agent_6, tick: 743}
  task_41: {agent: agent_1, tick: 219}
  task_42: {agent: agent_6, tick: 161}
  task_43: {agent: agent_7, tick: 124}
  task_44: {agent: agent_4, tick: 910}
  task_45: {agent: agent_9, tick: 518}
  task_46: {agent: agent_1, tick: 397}
  task_47: {agent: agent_9, tick: 152}
  task_48: {agent: agent_3, tick: 569}
  task_49: {agent: agent_3, tick: 765}
  task_50: {agent: agent_3, tick: 390}
  task_51: {agent: agent_9, tick: 838}
  task_52: {agent: agent_8, tick: 180}
  task_53: {agent: agent_9, tick: 932}
  task_54: {agent: agent_9, tick: 188}
  task_55: {agent: agent_5, tick: 551}
  task_56: {agent: agent_5, tick: 389}
  task_57: {agent: agent_6, tick: 468}
  task_58: {agent: agent_8, tick: 235}
  task_59: {agent: agent_6, tick: 532}
  task_60: {agent: agent_0, tick: 119}
  task_61: {agent: agent_3, tick: 250}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_0, tick: 552}
  task_64: {agent: agent_5, tick: 91}
  task_65: {agent: agent_6, tick: 825}
  task_66: {agent: agent_7, tick: 786}
  task_67: {agent: agent_1, tick: 142}
  task_68: {agent: agent_1, tick: 573}
  task_69: {agent: agent_4, tick: 704}
  task_70: {agent: agent_4, tick: 158}
  task_71: {agent: agent_8, tick: 933}
  task_72: {agent: agent_0, tick: 44}
  task_73: {agent: agent_8, tick: 825}
  task_74: {agent: agent_5, tick: 145}
  task_75: {agent: agent_5, tick: 484}
  task_76: {agent: agent_3, tick: 64}
  task_77: {agent: agent_2, tick: 197}
  task_78: {agent: agent_5, tick: 786}
  task_79: {agent: agent_5, tick: 584}
  task_80: {agent: agent_3, tick: 943}
  task_81: {agent: agent_8, tick: 94}
  task_82: {agent: agent_2, tick: 59}
  task_83: {agent: agent_6, tick: 229}
  task_84: {agent: agent_2, tick: 763}
  task_85: {agent: agent_0, tick: 815}
  task_86: {agent: agent_4, tick: 495}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_6, tick: 50}
  task_89: {agent: agent_6, tick: 894}
  task_90: {agent: agent_3, tick: 196}
  task_91: {agent: agent_9, tick: 795}
  task_92: {agent: agent_6, tick: 205}
  task_93: {agent: agent_6, tick: 384}
  task_94: {agent: agent_2, tick: 442}
  task_95: {agent: agent_4, tick: 382}
  task_96: {agent: agent_9, tick: 85}
  task_97: {agent: agent_7, tick: 424}
  task_98: {agent: agent_8, tick: 55}
  task_99: {agent: agent_4, tick: 553}
wall_time_s: 0.367760464
