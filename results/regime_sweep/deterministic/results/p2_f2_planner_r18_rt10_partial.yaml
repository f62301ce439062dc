mission: problem_2
approach: planner
seed: 122018
makespan_ticks: 695
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 237, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_0, tick: 484, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 450}
  task_1: {agent: agent_7, tick: 308}
  task_2: {agent: agent_3, tick: 195}
  task_3: {agent: agent_2, tick: 440}
  task_4: {agent: agent_9, tick: 58}
  task_5: {agent: agent_6, tick: 611}
  task_6: {agent: agent_7, tick: 667}
  task_7: {agent: agent_7, tick: 127}
  task_8: {agent: agent_0, tick: 691}
  task_9: {agent: agent_1, tick: 554}
  task_10: {agent: agent_1, tick: 456}
  task_11: {agent: agent_4, tick: 369}
  task_12: {agent: agent_0, tick: 104}
  task_13: {agent: agent_3, tick: 64}
  task_14: {agent: agent_2, tick: 474}
  task_15: {agent: agent_5, tick: 432}
  task_16: {agent: agent_4, tick: 680}
  task_17: {agent: agent_7, tick: 603}
  task_18: {agent: agent_6, tick: 678}
  task_19: {agent: agent_5, tick: 620}
  task_20: {agent: agent_9, tick: 313}
  task_21: {agent: agent_3, tick: 118}
  task_22: {agent: agent_6, tick: 553}
  task_23: {agent: agent_1, tick: 309}
  task_24: {agent: agent_7, tick: 411}
  task_25: {agent: agent_5, tick: 347}
  task_26: {agent: agent_0, tick: 199}
  task_27: {agent: agent_5, tick: 318}
  task_28: {agent: agent_6, tick: 61}
  task_29: {agent: agent_0, tick: 575}
  task_30: {agent: agent_5, tick: 93}
  task_31: {agent: agent_1, tick: 349}
  task_32: {agent: agent_4, tick: 550}
  task_33: {agent: agent_3, tick: 639}
  task_34: {agent: agent_8, tick: 196}
  task_35: {agent: agent_4, tick: 479}
  task_36: {agent: agent_4, tick: 408}
  task_37: {agent: agent_6, tick: 297}
  task_38: {agent: agent_2, tick: 397}
  task_39: {agent: agent_2, tick: 694}
  task_40: {agent: agent_2, tick: 592}
  task_41: {agent: agent_7, tick: 99}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 59}
  task_44: {agent: agent_3, tick: 687}
  task_45: {agent: agent_3, tick: 392}
  task_46: {agent: agent_7, tick: 535}
  task_47: {agent: agent_9, tick: 394}
  task_48: {agent: agent_9, tick: 565}
  task_49: {agent: agent_8, tick: 355}
  task_50: {agent: agent_8, tick: 294}
  task_51: {agent: agent_6, tick: 177}
  task_52: {agent: agent_6, tick: 204}
  task_53: {agent: agent_9, tick: 520}
  task_54: {agent: agent_0, tick: 59}
  task_55: {agent: agent_8, tick: 130}
  task_56: {agent: agent_3, tick: 162}
  task_57: {agent: agent_2, tick: 629}
  task_58: {agent: agent_4, tick: 238}
  task_59: {agent: agent_6, tick: 150}
  task_60: {agent: agent_0, tick: 293}
  task_61: {agent: agent_0, tick: 423}
  task_62: {agent: agent_1, tick: 142}
  task_63: {agent: agent_5, tick: 393}
  task_64: {agent: agent_5, tick: 160}
  task_65: {agent: agent_5, tick: 550}
  task_66: {agent: agent_5, tick: 653}
  task_67: {agent: agent_7, tick: 178}
  task_68: {agent: agent_9, tick: 114}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 347}
  task_71: {agent: agent_4, tick: 595}
  task_72: {agent: agent_5, tick: 683}
  task_73: {agent: agent_6, tick: 355}
  task_74: {agent: agent_5, tick: 214}
  task_75: {agent: agent_4, tick: 455}
  task_76: {agent: agent_4, tick: 140}
  task_77: {agent: agent_2, tick: 547}
  task_78: {agent: agent_6, tick: 427}
  task_79: {agent: agent_4, tick: 177}
  task_80: {agent: agent_8, tick: 655}
  task_81: {agent: agent_8, tick: 593}
  task_82: {agent: agent_5, tick: 485}
  task_83: {agent: agent_0, tick: 344}
  task_84: {agent: agent_4, tick: 73}
  task_85: {agent: agent_9, tick: 670}
  task_86: {agent: agent_3, tick: 550}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_2, tick: 313}
  task_89: {agent: agent_2, tick: 237}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 183}
  task_92: {agent: agent_0, tick: 482}
  task_93: {agent: agent_5, tick: 64}
  task_94: {agent: agent_4, tick: 321}
  task_95: {agent: agent_8, tick: 693}
  task_96: {agent: agent_0, tick: 150}
  task_97: {agent: agent_7, tick: 463}
  task_98: {agent: agent_8, tick: 554}
  task_99: {agent: agent_3, tick: 454}
wall_time_s: 0.31593169
