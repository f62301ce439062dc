mission: problem_2
approach: adaptive
seed: 122029
makespan_ticks: 719
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 237, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_5, tick: 475, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 715}
  task_1: {agent: agent_1, tick: 44}
  task_2: {agent: agent_5, tick: 625}
  task_3: {agent: agent_6, tick: 388}
  task_4: {agent: agent_7, tick: 29}
  task_5: {agent: agent_3, tick: 222}
  task_6: {agent: agent_7, tick: 90}
  task_7: {agent: agent_1, tick: 530}
  task_8: {agent: agent_9, tick: 645}
  task_9: {agent: agent_0, tick: 458}
  task_10: {agent: agent_1, tick: 128}
  task_11: {agent: agent_5, tick: 388}
  task_12: {agent: agent_8, tick: 705}
  task_13: {agent: agent_6, tick: 586}
  task_14: {agent: agent_4, tick: 59}
  task_15: {agent: agent_3, tick: 613}
  task_16: {agent: agent_8, tick: 518}
  task_17: {agent: agent_9, tick: 539}
  task_18: {agent: agent_9, tick: 336}
  task_19: {agent: agent_4, tick: 442}
  task_20: {agent: agent_0, tick: 79}
  task_21: {agent: agent_4, tick: 717}
  task_22: {agent: agent_3, tick: 312}
  task_23: {agent: agent_7, tick: 626}
  task_24: {agent: agent_7, tick: 553}
  task_25: {agent: agent_5, tick: 133}
  task_26: {agent: agent_9, tick: 39}
  task_27: {agent: agent_5, tick: 104}
  task_28: {agent: agent_4, tick: 353}
  task_29: {agent: agent_6, tick: 139}
  task_30: {agent: agent_5, tick: 702}
  task_31: {agent: agent_5, tick: 659}
  task_32: {agent: agent_5, tick: 265}
  task_33: {agent: agent_2, tick: 547}
  task_34: {agent: agent_3, tick: 166}
  task_35: {agent: agent_5, tick: 331}
  task_36: {agent: agent_3, tick: 346}
  task_37: {agent: agent_8, tick: 660}
  task_38: {agent: agent_4, tick: 99}
  task_39: {agent: agent_2, tick: 718}
  task_40: {agent: agent_5, tick: 543}
  task_41: {agent: agent_1, tick: 324}
  task_42: {agent: agent_2, tick: 379}
  task_43: {agent: agent_1, tick: 284}
  task_44: {agent: agent_8, tick: 190}
  task_45: {agent: agent_6, tick: 71}
  task_46: {agent: agent_1, tick: 617}
  task_47: {agent: agent_9, tick: 113}
  task_48: {agent: agent_6, tick: 634}
  task_49: {agent: agent_5, tick: 202}
  task_50: {agent: agent_5, tick: 236}
  task_51: {agent: agent_6, tick: 335}
  task_52: {agent: agent_8, tick: 432}
  task_53: {agent: agent_6, tick: 448}
  task_54: {agent: agent_9, tick: 149}
  task_55: {agent: agent_8, tick: 611}
  task_56: {agent: agent_4, tick: 662}
  task_57: {agent: agent_2, tick: 589}
  task_58: {agent: agent_8, tick: 137}
  task_59: {agent: agent_3, tick: 454}
  task_60: {agent: agent_9, tick: 238}
  task_61: {agent: agent_9, tick: 696}
  task_62: {agent: agent_7, tick: 211}
  task_63: {agent: agent_1, tick: 413}
  task_64: {agent: agent_3, tick: 78}
  task_65: {agent: agent_2, tick: 284}
  task_66: {agent: agent_0, tick: 351}
  task_67: {agent: agent_1, tick: 460}
  task_68: {agent: agent_7, tick: 438}
  task_69: {agent: agent_8, tick: 388}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_6, tick: 704}
  task_72: {agent: agent_1, tick: 217}
  task_73: {agent: agent_0, tick: 166}
  task_74: {agent: agent_5, tick: 448}
  task_75: {agent: agent_4, tick: 596}
  task_76: {agent: agent_5, tick: 66}
  task_77: {agent: agent_6, tick: 291}
  task_78: {agent: agent_2, tick: 665}
  task_79: {agent: agent_8, tick: 544}
  task_80: {agent: agent_4, tick: 200}
  task_81: {agent: agent_4, tick: 220}
  task_82: {agent: agent_2, tick: 424}
  task_83: {agent: agent_4, tick: 501}
  task_84: {agent: agent_2, tick: 156}
  task_85: {agent: agent_6, tick: 534}
  task_86: {agent: agent_4, tick: 293}
  task_87: {agent: agent_7, tick: 145}
  task_88: {agent: agent_2, tick: 238}
  task_89: {agent: agent_6, tick: 188}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 442}
  task_92: {agent: agent_3, tick: 583}
  task_93: {agent: agent_6, tick: 624}
  task_94: {agent: agent_3, tick: 120}
  task_95: {agent: agent_8, tick: 32}
  task_96: {agent: agent_8, tick: 231}
  task_97: {agent: agent_7, tick: 366}
  task_98: {agent: agent_3, tick: 681}
  task_99: {agent: agent_8, tick: 341}
wall_time_s: 0.364233016
