mission: problem_2
approach: glocal
seed: 123004
makespan_ticks: 861
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 193, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_8, tick: 549, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_3, tick: 688, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 3}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 219}
  task_1: {agent: agent_1, tick: 250}
  task_2: {agent: agent_3, tick: 463}
  task_3: {agent: agent_2, tick: 386}
  task_4: {agent: agent_0, tick: 285}
  task_5: {agent: agent_3, tick: 242}
  task_6: {agent: agent_1, tick: 312}
  task_7: {agent: agent_9, tick: 559}
  task_8: {agent: agent_9, tick: 248}
  task_9: {agent: agent_0, tick: 412}
  task_10: {agent: agent_7, tick: 544}
  task_11: {agent: agent_3, tick: 567}
  task_12: {agent: agent_6, tick: 391}
  task_13: {agent: agent_0, tick: 470}
  task_14: {agent: agent_2, tick: 419}
  task_15: {agent: agent_4, tick: 366}
  task_16: {agent: agent_5, tick: 56}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_0, tick: 557}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 91}
  task_21: {agent: agent_4, tick: 213}
  task_22: {agent: agent_3, tick: 376}
  task_23: {agent: agent_7, tick: 302}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_4, tick: 399}
  task_26: {agent: agent_6, tick: 436}
  task_27: {agent: agent_4, tick: 324}
  task_28: {agent: agent_2, tick: 511}
  task_29: {agent: agent_9, tick: 525}
  task_30: {agent: agent_4, tick: 243}
  task_31: {agent: agent_5, tick: 425}
  task_32: {agent: agent_4, tick: 308}
  task_33: {agent: agent_2, tick: 339}
  task_34: {agent: agent_3, tick: 285}
  task_35: {agent: agent_4, tick: 97}
  task_36: {agent: agent_3, tick: 317}
  task_37: {agent: agent_0, tick: 134}
  task_38: {agent: agent_2, tick: 459}
  task_39: {agent: agent_6, tick: 559}
  task_40: {agent: agent_2, tick: 211}
  task_41: {agent: agent_8, tick: 300}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_8, tick: 530}
  task_44: {agent: agent_4, tick: 860}
  task_45: {agent: agent_8, tick: 487}
  task_46: {agent: agent_1, tick: 349}
  task_47: {agent: agent_0, tick: 88}
  task_48: {agent: agent_9, tick: 369}
  task_49: {agent: agent_4, tick: 535}
  task_50: {agent: agent_4, tick: 570}
  task_51: {agent: agent_0, tick: 249}
  task_52: {agent: agent_0, tick: 230}
  task_53: {agent: agent_3, tick: 84}
  task_54: {agent: agent_7, tick: 184}
  task_55: {agent: agent_3, tick: 648}
  task_56: {agent: agent_3, tick: 516}
  task_57: {agent: agent_5, tick: 355}
  task_58: {agent: agent_4, tick: 807}
  task_59: {agent: agent_2, tick: 275}
  task_60: {agent: agent_9, tick: 437}
  task_61: {agent: agent_9, tick: 194}
  task_62: {agent: agent_7, tick: 421}
  task_63: {agent: agent_1, tick: 199}
  task_64: {agent: agent_4, tick: 146}
  task_65: {agent: agent_5, tick: 262}
  task_66: {agent: agent_8, tick: 336}
  task_67: {agent: agent_7, tick: 454}
  task_68: {agent: agent_1, tick: 390}
  task_69: {agent: agent_8, tick: 370}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 348}
  task_72: {agent: agent_1, tick: 102}
  task_73: {agent: agent_0, tick: 193}
  task_74: {agent: agent_3, tick: 140}
  task_75: {agent: agent_3, tick: 67}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 569}
  task_78: {agent: agent_6, tick: 506}
  task_79: {agent: agent_3, tick: 680}
  task_80: {agent: agent_8, tick: 169}
  task_81: {agent: agent_8, tick: 106}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_9, tick: 114}
  task_84: {agent: agent_6, tick: 220}
  task_85: {agent: agent_3, tick: 438}
  task_86: {agent: agent_5, tick: 112}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_5, tick: 219}
  task_89: {agent: agent_6, tick: 145}
  task_90: {agent: agent_4, tick: 469}
  task_91: {agent: agent_9, tick: 349}
  task_92: {agent: agent_6, tick: 275}
  task_93: {agent: agent_4, tick: 277}
  task_94: {agent: agent_3, tick: 180}
  task_95: {agent: agent_8, tick: 422}
  task_96: {agent: agent_1, tick: 564}
  task_97: {agent: agent_1, tick: 452}
  task_98: {agent: agent_8, tick: 268}
  task_99: {agent: agent_5, tick: 171}
wall_time_s: 0.113880207
