mission: problem_2
approach: planner
seed: 122022
makespan_ticks: 786
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 186, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 495, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 376}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_6, tick: 414}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_4, tick: 785}
  task_6: {agent: agent_7, tick: 462}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 357}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 464}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_8, tick: 235}
  task_14: {agent: agent_2, tick: 412}
  task_15: {agent: agent_8, tick: 701}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_0, tick: 575}
  task_18: {agent: agent_6, tick: 387}
  task_19: {agent: agent_3, tick: 607}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_4, tick: 603}
  task_22: {agent: agent_4, tick: 727}
  task_23: {agent: agent_9, tick: 243}
  task_24: {agent: agent_1, tick: 620}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_4, tick: 348}
  task_27: {agent: agent_3, tick: 305}
  task_28: {agent: agent_2, tick: 586}
  task_29: {agent: agent_3, tick: 398}
  task_30: {agent: agent_4, tick: 545}
  task_31: {agent: agent_1, tick: 674}
  task_32: {agent: agent_3, tick: 319}
  task_33: {agent: agent_2, tick: 261}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 779}
  task_37: {agent: agent_6, tick: 229}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_2, tick: 651}
  task_40: {agent: agent_2, tick: 364}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_3, tick: 739}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 300}
  task_45: {agent: agent_6, tick: 764}
  task_46: {agent: agent_1, tick: 364}
  task_47: {agent: agent_6, tick: 686}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_8, tick: 781}
  task_50: {agent: agent_5, tick: 544}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_6, tick: 315}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_4, tick: 647}
  task_57: {agent: agent_6, tick: 266}
  task_58: {agent: agent_8, tick: 591}
  task_59: {agent: agent_2, tick: 331}
  task_60: {agent: agent_4, tick: 435}
  task_61: {agent: agent_0, tick: 409}
  task_62: {agent: agent_7, tick: 226}
  task_63: {agent: agent_7, tick: 314}
  task_64: {agent: agent_5, tick: 654}
  task_65: {agent: agent_5, tick: 380}
  task_66: {agent: agent_9, tick: 602}
  task_67: {agent: agent_7, tick: 361}
  task_68: {agent: agent_7, tick: 635}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_3, tick: 288}
  task_72: {agent: agent_8, tick: 307}
  task_73: {agent: agent_6, tick: 605}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_5, tick: 736}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_4, tick: 247}
  task_78: {agent: agent_2, tick: 730}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_5, tick: 335}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_3, tick: 674}
  task_83: {agent: agent_8, tick: 658}
  task_84: {agent: agent_5, tick: 464}
  task_85: {agent: agent_6, tick: 480}
  task_86: {agent: agent_3, tick: 527}
  task_87: {agent: agent_7, tick: 577}
  task_88: {agent: agent_3, tick: 461}
  task_89: {agent: agent_2, tick: 468}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 266}
  task_92: {agent: agent_3, tick: 784}
  task_93: {agent: agent_5, tick: 589}
  task_94: {agent: agent_5, tick: 696}
  task_95: {agent: agent_8, tick: 418}
  task_96: {agent: agent_1, tick: 280}
  task_97: {agent: agent_7, tick: 697}
  task_98: {agent: agent_5, tick: 247}
  task_99: {agent: agent_8, tick: 481}
wall_time_s: 0.417812418
