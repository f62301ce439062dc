mission: problem_2
approach: planner
seed: 122027
makespan_ticks: 682
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 157, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_6, tick: 358, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 624}
  task_1: {agent: agent_7, tick: 465}
  task_2: {agent: agent_5, tick: 681}
  task_3: {agent: agent_2, tick: 321}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_5, tick: 645}
  task_6: {agent: agent_1, tick: 296}
  task_7: {agent: agent_0, tick: 221}
  task_8: {agent: agent_9, tick: 515}
  task_9: {agent: agent_9, tick: 564}
  task_10: {agent: agent_9, tick: 462}
  task_11: {agent: agent_5, tick: 508}
  task_12: {agent: agent_0, tick: 306}
  task_13: {agent: agent_6, tick: 392}
  task_14: {agent: agent_2, tick: 286}
  task_15: {agent: agent_8, tick: 246}
  task_16: {agent: agent_4, tick: 528}
  task_17: {agent: agent_7, tick: 526}
  task_18: {agent: agent_6, tick: 543}
  task_19: {agent: agent_4, tick: 337}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_5, tick: 452}
  task_22: {agent: agent_6, tick: 479}
  task_23: {agent: agent_7, tick: 214}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_6, tick: 247}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 266}
  task_28: {agent: agent_4, tick: 474}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_4, tick: 681}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_4, tick: 627}
  task_33: {agent: agent_3, tick: 529}
  task_34: {agent: agent_5, tick: 590}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_5, tick: 547}
  task_37: {agent: agent_0, tick: 439}
  task_38: {agent: agent_2, tick: 679}
  task_39: {agent: agent_2, tick: 554}
  task_40: {agent: agent_4, tick: 195}
  task_41: {agent: agent_1, tick: 448}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_1, tick: 512}
  task_44: {agent: agent_3, tick: 451}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 514}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_9, tick: 598}
  task_49: {agent: agent_8, tick: 338}
  task_50: {agent: agent_8, tick: 382}
  task_51: {agent: agent_0, tick: 476}
  task_52: {agent: agent_9, tick: 319}
  task_53: {agent: agent_9, tick: 188}
  task_54: {agent: agent_7, tick: 602}
  task_55: {agent: agent_3, tick: 217}
  task_56: {agent: agent_5, tick: 396}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_2, tick: 420}
  task_60: {agent: agent_0, tick: 561}
  task_61: {agent: agent_6, tick: 674}
  task_62: {agent: agent_0, tick: 680}
  task_63: {agent: agent_7, tick: 414}
  task_64: {agent: agent_5, tick: 329}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_7, tick: 317}
  task_67: {agent: agent_0, tick: 643}
  task_68: {agent: agent_1, tick: 607}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_4, tick: 419}
  task_71: {agent: agent_6, tick: 307}
  task_72: {agent: agent_7, tick: 556}
  task_73: {agent: agent_9, tick: 282}
  task_74: {agent: agent_3, tick: 283}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 599}
  task_77: {agent: agent_2, tick: 635}
  task_78: {agent: agent_2, tick: 501}
  task_79: {agent: agent_5, tick: 250}
  task_80: {agent: agent_8, tick: 574}
  task_81: {agent: agent_8, tick: 511}
  task_82: {agent: agent_6, tick: 202}
  task_83: {agent: agent_8, tick: 668}
  task_84: {agent: agent_2, tick: 224}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_5, tick: 197}
  task_87: {agent: agent_1, tick: 234}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_3, tick: 604}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 671}
  task_92: {agent: agent_8, tick: 445}
  task_93: {agent: agent_6, tick: 351}
  task_94: {agent: agent_3, tick: 323}
  task_95: {agent: agent_4, tick: 264}
  task_96: {agent: agent_7, tick: 658}
  task_97: {agent: agent_1, tick: 669}
  task_98: {agent: agent_3, tick: 677}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.332668565
