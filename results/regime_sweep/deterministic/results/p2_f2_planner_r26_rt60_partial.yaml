mission: problem_2
approach: planner
seed: 122026
makespan_ticks: 846
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_4, tick: 570, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 310}
  task_1: {agent: agent_9, tick: 345}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_5, tick: 567}
  task_4: {agent: agent_7, tick: 716}
  task_5: {agent: agent_2, tick: 566}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_7, tick: 320}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 381}
  task_10: {agent: agent_9, tick: 684}
  task_11: {agent: agent_3, tick: 504}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_3, tick: 535}
  task_14: {agent: agent_5, tick: 501}
  task_15: {agent: agent_3, tick: 776}
  task_16: {agent: agent_8, tick: 502}
  task_17: {agent: agent_9, tick: 474}
  task_18: {agent: agent_4, tick: 345}
  task_19: {agent: agent_5, tick: 823}
  task_20: {agent: agent_0, tick: 536}
  task_21: {agent: agent_3, tick: 674}
  task_22: {agent: agent_4, tick: 403}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_7, tick: 452}
  task_25: {agent: agent_2, tick: 828}
  task_26: {agent: agent_6, tick: 390}
  task_27: {agent: agent_8, tick: 319}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_2, tick: 762}
  task_31: {agent: agent_1, tick: 452}
  task_32: {agent: agent_3, tick: 728}
  task_33: {agent: agent_2, tick: 346}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_4, tick: 284}
  task_37: {agent: agent_0, tick: 269}
  task_38: {agent: agent_6, tick: 729}
  task_39: {agent: agent_6, tick: 270}
  task_40: {agent: agent_6, tick: 781}
  task_41: {agent: agent_1, tick: 275}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_0, tick: 673}
  task_44: {agent: agent_8, tick: 841}
  task_45: {agent: agent_0, tick: 843}
  task_46: {agent: agent_9, tick: 314}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_4, tick: 557}
  task_49: {agent: agent_8, tick: 287}
  task_50: {agent: agent_8, tick: 354}
  task_51: {agent: agent_0, tick: 324}
  task_52: {agent: agent_0, tick: 305}
  task_53: {agent: agent_3, tick: 396}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_3, tick: 330}
  task_56: {agent: agent_4, tick: 525}
  task_57: {agent: agent_2, tick: 474}
  task_58: {agent: agent_8, tick: 677}
  task_59: {agent: agent_6, tick: 845}
  task_60: {agent: agent_0, tick: 443}
  task_61: {agent: agent_4, tick: 843}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_7, tick: 673}
  task_64: {agent: agent_2, tick: 717}
  task_65: {agent: agent_6, tick: 533}
  task_66: {agent: agent_9, tick: 418}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_9, tick: 534}
  task_69: {agent: agent_5, tick: 664}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_0, tick: 368}
  task_73: {agent: agent_6, tick: 350}
  task_74: {agent: agent_3, tick: 452}
  task_75: {agent: agent_3, tick: 380}
  task_76: {agent: agent_8, tick: 437}
  task_77: {agent: agent_6, tick: 463}
  task_78: {agent: agent_2, tick: 430}
  task_79: {agent: agent_5, tick: 529}
  task_80: {agent: agent_5, tick: 390}
  task_81: {agent: agent_6, tick: 559}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_4, tick: 763}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_4, tick: 465}
  task_86: {agent: agent_5, tick: 447}
  task_87: {agent: agent_0, tick: 752}
  task_88: {agent: agent_6, tick: 662}
  task_89: {agent: agent_4, tick: 723}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 672}
  task_95: {agent: agent_8, tick: 753}
  task_96: {agent: agent_1, tick: 708}
  task_97: {agent: agent_1, tick: 806}
  task_98: {agent: agent_3, tick: 844}
  task_99: {agent: agent_5, tick: 748}
wall_time_s: 0.294947757
