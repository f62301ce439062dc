mission: problem_2
approach: glocal
seed: 122027
makespan_ticks: 961
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 157, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_6, tick: 588, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 519}
  task_1: {agent: agent_1, tick: 539}
  task_2: {agent: agent_4, tick: 960}
  task_3: {agent: agent_2, tick: 585}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_6, tick: 513}
  task_6: {agent: agent_1, tick: 340}
  task_7: {agent: agent_7, tick: 550}
  task_8: {agent: agent_0, tick: 536}
  task_9: {agent: agent_0, tick: 431}
  task_10: {agent: agent_0, tick: 483}
  task_11: {agent: agent_5, tick: 548}
  task_12: {agent: agent_4, tick: 300}
  task_13: {agent: agent_4, tick: 866}
  task_14: {agent: agent_2, tick: 619}
  task_15: {agent: agent_5, tick: 657}
  task_16: {agent: agent_8, tick: 163}
  task_17: {agent: agent_7, tick: 413}
  task_18: {agent: agent_9, tick: 193}
  task_19: {agent: agent_4, tick: 473}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_4, tick: 841}
  task_22: {agent: agent_9, tick: 636}
  task_23: {agent: agent_7, tick: 188}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_4, tick: 587}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_4, tick: 600}
  task_28: {agent: agent_2, tick: 677}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_4, tick: 782}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_5, tick: 608}
  task_33: {agent: agent_5, tick: 254}
  task_34: {agent: agent_5, tick: 410}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_5, tick: 442}
  task_37: {agent: agent_4, tick: 256}
  task_38: {agent: agent_2, tick: 282}
  task_39: {agent: agent_2, tick: 405}
  task_40: {agent: agent_2, tick: 540}
  task_41: {agent: agent_1, tick: 397}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_1, tick: 462}
  task_44: {agent: agent_5, tick: 302}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 466}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_6, tick: 258}
  task_49: {agent: agent_4, tick: 673}
  task_50: {agent: agent_4, tick: 707}
  task_51: {agent: agent_0, tick: 331}
  task_52: {agent: agent_4, tick: 217}
  task_53: {agent: agent_6, tick: 532}
  task_54: {agent: agent_0, tick: 174}
  task_55: {agent: agent_8, tick: 470}
  task_56: {agent: agent_5, tick: 498}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_4, tick: 189}
  task_60: {agent: agent_6, tick: 431}
  task_61: {agent: agent_0, tick: 588}
  task_62: {agent: agent_9, tick: 315}
  task_63: {agent: agent_1, tick: 620}
  task_64: {agent: agent_4, tick: 919}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_0, tick: 233}
  task_67: {agent: agent_7, tick: 338}
  task_68: {agent: agent_7, tick: 260}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 701}
  task_71: {agent: agent_9, tick: 492}
  task_72: {agent: agent_7, tick: 593}
  task_73: {agent: agent_8, tick: 631}
  task_74: {agent: agent_8, tick: 536}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_8, tick: 397}
  task_77: {agent: agent_2, tick: 344}
  task_78: {agent: agent_2, tick: 484}
  task_79: {agent: agent_8, tick: 667}
  task_80: {agent: agent_8, tick: 273}
  task_81: {agent: agent_8, tick: 292}
  task_82: {agent: agent_6, tick: 188}
  task_83: {agent: agent_6, tick: 211}
  task_84: {agent: agent_6, tick: 350}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_4, tick: 368}
  task_87: {agent: agent_0, tick: 300}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_2, tick: 237}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 433}
  task_92: {agent: agent_0, tick: 647}
  task_93: {agent: agent_4, tick: 752}
  task_94: {agent: agent_6, tick: 575}
  task_95: {agent: agent_4, tick: 400}
  task_96: {agent: agent_1, tick: 232}
  task_97: {agent: agent_9, tick: 580}
  task_98: {agent: agent_5, tick: 725}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.118971717
