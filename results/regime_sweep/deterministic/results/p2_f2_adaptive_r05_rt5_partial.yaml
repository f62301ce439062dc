mission: problem_2
approach: adaptive
seed: 122005
makespan_ticks: 705
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 443, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_3, tick: 612, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 1, agents: 1}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 312}
  task_1: {agent: agent_7, tick: 522}
  task_2: {agent: agent_4, tick: 305}
  task_3: {agent: agent_5, tick: 58}
  task_4: {agent: agent_7, tick: 236}
  task_5: {agent: agent_4, tick: 435}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_1, tick: 280}
  task_8: {agent: agent_3, tick: 311}
  task_9: {agent: agent_7, tick: 320}
  task_10: {agent: agent_7, tick: 372}
  task_11: {agent: agent_5, tick: 588}
  task_12: {agent: agent_0, tick: 593}
  task_13: {agent: agent_4, tick: 174}
  task_14: {agent: agent_2, tick: 287}
  task_15: {agent: agent_3, tick: 372}
  task_16: {agent: agent_8, tick: 78}
  task_17: {agent: agent_1, tick: 349}
  task_18: {agent: agent_4, tick: 376}
  task_19: {agent: agent_8, tick: 525}
  task_20: {agent: agent_9, tick: 227}
  task_21: {agent: agent_4, tick: 228}
  task_22: {agent: agent_0, tick: 413}
  task_23: {agent: agent_5, tick: 413}
  task_24: {agent: agent_7, tick: 177}
  task_25: {agent: agent_3, tick: 159}
  task_26: {agent: agent_0, tick: 549}
  task_27: {agent: agent_3, tick: 130}
  task_28: {agent: agent_2, tick: 379}
  task_29: {agent: agent_9, tick: 704}
  task_30: {agent: agent_3, tick: 72}
  task_31: {agent: agent_1, tick: 545}
  task_32: {agent: agent_3, tick: 115}
  task_33: {agent: agent_6, tick: 388}
  task_34: {agent: agent_5, tick: 495}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 452}
  task_37: {agent: agent_0, tick: 508}
  task_38: {agent: agent_2, tick: 327}
  task_39: {agent: agent_4, tick: 597}
  task_40: {agent: agent_5, tick: 212}
  task_41: {agent: agent_8, tick: 543}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 186}
  task_44: {agent: agent_4, tick: 557}
  task_45: {agent: agent_9, tick: 300}
  task_46: {agent: agent_1, tick: 505}
  task_47: {agent: agent_9, tick: 378}
  task_48: {agent: agent_0, tick: 250}
  task_49: {agent: agent_3, tick: 257}
  task_50: {agent: agent_3, tick: 196}
  task_51: {agent: agent_9, tick: 496}
  task_52: {agent: agent_9, tick: 523}
  task_53: {agent: agent_0, tick: 440}
  task_54: {agent: agent_8, tick: 193}
  task_55: {agent: agent_5, tick: 331}
  task_56: {agent: agent_4, tick: 272}
  task_57: {agent: agent_2, tick: 591}
  task_58: {agent: agent_5, tick: 267}
  task_59: {agent: agent_2, tick: 560}
  task_60: {agent: agent_9, tick: 586}
  task_61: {agent: agent_6, tick: 592}
  task_62: {agent: agent_1, tick: 243}
  task_63: {agent: agent_1, tick: 431}
  task_64: {agent: agent_4, tick: 143}
  task_65: {agent: agent_2, tick: 178}
  task_66: {agent: agent_1, tick: 128}
  task_67: {agent: agent_7, tick: 594}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_5, tick: 157}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 113}
  task_72: {agent: agent_9, tick: 168}
  task_73: {agent: agent_9, tick: 461}
  task_74: {agent: agent_4, tick: 99}
  task_75: {agent: agent_4, tick: 477}
  task_76: {agent: agent_5, tick: 124}
  task_77: {agent: agent_6, tick: 450}
  task_78: {agent: agent_2, tick: 478}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_3, tick: 487}
  task_81: {agent: agent_3, tick: 588}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_6, tick: 513}
  task_84: {agent: agent_6, tick: 116}
  task_85: {agent: agent_0, tick: 354}
  task_86: {agent: agent_8, tick: 250}
  task_87: {agent: agent_7, tick: 481}
  task_88: {agent: agent_3, tick: 530}
  task_89: {agent: agent_2, tick: 247}
  task_90: {agent: agent_6, tick: 210}
  task_91: {agent: agent_0, tick: 123}
  task_92: {agent: agent_0, tick: 197}
  task_93: {agent: agent_6, tick: 276}
  task_94: {agent: agent_5, tick: 539}
  task_95: {agent: agent_3, tick: 560}
  task_96: {agent: agent_8, tick: 150}
  task_97: {agent: agent_1, tick: 584}
  task_98: {agent: agent_8, tick: 361}
  task_99: {agent: agent_8, tick: 450}
wall_time_s: 0.267399643
