mission: problem_2
approach: adaptive
seed: 122022
makespan_ticks: 881
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 186, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 550, repaired_by: agents, cause: injected, kind: partial, capability: camera}
replans: {planner: 1, agents: 1}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 431}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_6, tick: 469}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_2, tick: 762}
  task_6: {agent: agent_7, tick: 517}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 412}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 519}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_8, tick: 290}
  task_14: {agent: agent_2, tick: 467}
  task_15: {agent: agent_8, tick: 757}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_7, tick: 744}
  task_18: {agent: agent_6, tick: 442}
  task_19: {agent: agent_8, tick: 640}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_5, tick: 624}
  task_22: {agent: agent_6, tick: 594}
  task_23: {agent: agent_9, tick: 298}
  task_24: {agent: agent_7, tick: 613}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_4, tick: 403}
  task_27: {agent: agent_3, tick: 360}
  task_28: {agent: agent_3, tick: 675}
  task_29: {agent: agent_3, tick: 453}
  task_30: {agent: agent_2, tick: 626}
  task_31: {agent: agent_1, tick: 606}
  task_32: {agent: agent_3, tick: 374}
  task_33: {agent: agent_2, tick: 316}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 717}
  task_37: {agent: agent_6, tick: 284}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_6, tick: 764}
  task_40: {agent: agent_2, tick: 419}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_4, tick: 716}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 355}
  task_45: {agent: agent_3, tick: 614}
  task_46: {agent: agent_1, tick: 419}
  task_47: {agent: agent_6, tick: 831}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_4, tick: 616}
  task_50: {agent: agent_4, tick: 554}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_6, tick: 370}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_5, tick: 668}
  task_57: {agent: agent_6, tick: 321}
  task_58: {agent: agent_3, tick: 818}
  task_59: {agent: agent_2, tick: 386}
  task_60: {agent: agent_4, tick: 490}
  task_61: {agent: agent_0, tick: 464}
  task_62: {agent: agent_7, tick: 281}
  task_63: {agent: agent_7, tick: 369}
  task_64: {agent: agent_2, tick: 693}
  task_65: {agent: agent_5, tick: 435}
  task_66: {agent: agent_8, tick: 575}
  task_67: {agent: agent_7, tick: 416}
  task_68: {agent: agent_1, tick: 717}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_3, tick: 343}
  task_72: {agent: agent_8, tick: 362}
  task_73: {agent: agent_3, tick: 758}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_3, tick: 880}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_4, tick: 302}
  task_78: {agent: agent_6, tick: 711}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_5, tick: 390}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_4, tick: 762}
  task_83: {agent: agent_8, tick: 677}
  task_84: {agent: agent_5, tick: 519}
  task_85: {agent: agent_6, tick: 535}
  task_86: {agent: agent_3, tick: 562}
  task_87: {agent: agent_7, tick: 699}
  task_88: {agent: agent_3, tick: 516}
  task_89: {agent: agent_2, tick: 523}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 321}
  task_92: {agent: agent_8, tick: 727}
  task_93: {agent: agent_2, tick: 597}
  task_94: {agent: agent_5, tick: 765}
  task_95: {agent: agent_8, tick: 473}
  task_96: {agent: agent_1, tick: 335}
  task_97: {agent: agent_1, tick: 645}
  task_98: {agent: agent_5, tick: 302}
  task_99: {agent: agent_8, tick: 536}
wall_time_s: 0.230692846
