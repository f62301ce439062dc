mission: problem_2
approach: glocal
seed: 122027
makespan_ticks: 799
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 157, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_6, tick: 373, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 362}
  task_1: {agent: agent_1, tick: 539}
  task_2: {agent: agent_4, tick: 543}
  task_3: {agent: agent_2, tick: 541}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_5, tick: 465}
  task_6: {agent: agent_1, tick: 340}
  task_7: {agent: agent_7, tick: 550}
  task_8: {agent: agent_0, tick: 591}
  task_9: {agent: agent_0, tick: 486}
  task_10: {agent: agent_0, tick: 538}
  task_11: {agent: agent_5, tick: 605}
  task_12: {agent: agent_0, tick: 218}
  task_13: {agent: agent_6, tick: 502}
  task_14: {agent: agent_2, tick: 575}
  task_15: {agent: agent_5, tick: 798}
  task_16: {agent: agent_8, tick: 163}
  task_17: {agent: agent_7, tick: 413}
  task_18: {agent: agent_9, tick: 193}
  task_19: {agent: agent_3, tick: 316}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_4, tick: 500}
  task_22: {agent: agent_9, tick: 636}
  task_23: {agent: agent_7, tick: 188}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_3, tick: 653}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_4, tick: 360}
  task_28: {agent: agent_2, tick: 633}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_4, tick: 442}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_5, tick: 749}
  task_33: {agent: agent_5, tick: 254}
  task_34: {agent: agent_5, tick: 410}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_5, tick: 499}
  task_37: {agent: agent_8, tick: 670}
  task_38: {agent: agent_2, tick: 238}
  task_39: {agent: agent_2, tick: 361}
  task_40: {agent: agent_2, tick: 496}
  task_41: {agent: agent_1, tick: 397}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_1, tick: 462}
  task_44: {agent: agent_5, tick: 302}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 466}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_6, tick: 248}
  task_49: {agent: agent_3, tick: 581}
  task_50: {agent: agent_3, tick: 616}
  task_51: {agent: agent_0, tick: 385}
  task_52: {agent: agent_8, tick: 571}
  task_53: {agent: agent_6, tick: 458}
  task_54: {agent: agent_0, tick: 174}
  task_55: {agent: agent_8, tick: 456}
  task_56: {agent: agent_5, tick: 554}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_4, tick: 189}
  task_60: {agent: agent_6, tick: 421}
  task_61: {agent: agent_0, tick: 642}
  task_62: {agent: agent_9, tick: 315}
  task_63: {agent: agent_1, tick: 620}
  task_64: {agent: agent_5, tick: 696}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_0, tick: 287}
  task_67: {agent: agent_7, tick: 338}
  task_68: {agent: agent_7, tick: 260}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 657}
  task_71: {agent: agent_9, tick: 492}
  task_72: {agent: agent_7, tick: 593}
  task_73: {agent: agent_8, tick: 641}
  task_74: {agent: agent_8, tick: 522}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_8, tick: 383}
  task_77: {agent: agent_2, tick: 300}
  task_78: {agent: agent_2, tick: 440}
  task_79: {agent: agent_8, tick: 702}
  task_80: {agent: agent_8, tick: 273}
  task_81: {agent: agent_3, tick: 393}
  task_82: {agent: agent_6, tick: 188}
  task_83: {agent: agent_3, tick: 496}
  task_84: {agent: agent_6, tick: 341}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_4, tick: 264}
  task_87: {agent: agent_0, tick: 355}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_3, tick: 245}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 433}
  task_92: {agent: agent_0, tick: 702}
  task_93: {agent: agent_4, tick: 412}
  task_94: {agent: agent_5, tick: 652}
  task_95: {agent: agent_4, tick: 296}
  task_96: {agent: agent_1, tick: 232}
  task_97: {agent: agent_9, tick: 580}
  task_98: {agent: agent_3, tick: 460}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.116217238
