mission: problem_2
approach: planner
seed: 122018
makespan_ticks: 792
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 237, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 488, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 483}
  task_1: {agent: agent_7, tick: 763}
  task_2: {agent: agent_3, tick: 195}
  task_3: {agent: agent_6, tick: 279}
  task_4: {agent: agent_9, tick: 58}
  task_5: {agent: agent_2, tick: 765}
  task_6: {agent: agent_1, tick: 330}
  task_7: {agent: agent_7, tick: 127}
  task_8: {agent: agent_0, tick: 396}
  task_9: {agent: agent_1, tick: 413}
  task_10: {agent: agent_1, tick: 630}
  task_11: {agent: agent_5, tick: 433}
  task_12: {agent: agent_0, tick: 104}
  task_13: {agent: agent_3, tick: 64}
  task_14: {agent: agent_4, tick: 506}
  task_15: {agent: agent_3, tick: 437}
  task_16: {agent: agent_5, tick: 691}
  task_17: {agent: agent_7, tick: 573}
  task_18: {agent: agent_4, tick: 659}
  task_19: {agent: agent_8, tick: 388}
  task_20: {agent: agent_4, tick: 473}
  task_21: {agent: agent_3, tick: 118}
  task_22: {agent: agent_4, tick: 717}
  task_23: {agent: agent_7, tick: 470}
  task_24: {agent: agent_7, tick: 397}
  task_25: {agent: agent_6, tick: 644}
  task_26: {agent: agent_0, tick: 199}
  task_27: {agent: agent_3, tick: 319}
  task_28: {agent: agent_6, tick: 61}
  task_29: {agent: agent_8, tick: 323}
  task_30: {agent: agent_5, tick: 93}
  task_31: {agent: agent_0, tick: 486}
  task_32: {agent: agent_5, tick: 301}
  task_33: {agent: agent_2, tick: 660}
  task_34: {agent: agent_8, tick: 196}
  task_35: {agent: agent_5, tick: 608}
  task_36: {agent: agent_4, tick: 598}
  task_37: {agent: agent_4, tick: 272}
  task_38: {agent: agent_2, tick: 463}
  task_39: {agent: agent_2, tick: 578}
  task_40: {agent: agent_2, tick: 407}
  task_41: {agent: agent_7, tick: 99}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 59}
  task_44: {agent: agent_4, tick: 314}
  task_45: {agent: agent_3, tick: 790}
  task_46: {agent: agent_7, tick: 311}
  task_47: {agent: agent_4, tick: 387}
  task_48: {agent: agent_0, tick: 442}
  task_49: {agent: agent_8, tick: 791}
  task_50: {agent: agent_5, tick: 340}
  task_51: {agent: agent_6, tick: 177}
  task_52: {agent: agent_6, tick: 204}
  task_53: {agent: agent_6, tick: 418}
  task_54: {agent: agent_0, tick: 59}
  task_55: {agent: agent_8, tick: 130}
  task_56: {agent: agent_3, tick: 162}
  task_57: {agent: agent_6, tick: 542}
  task_58: {agent: agent_4, tick: 238}
  task_59: {agent: agent_6, tick: 150}
  task_60: {agent: agent_0, tick: 285}
  task_61: {agent: agent_8, tick: 733}
  task_62: {agent: agent_1, tick: 142}
  task_63: {agent: agent_7, tick: 712}
  task_64: {agent: agent_5, tick: 160}
  task_65: {agent: agent_5, tick: 757}
  task_66: {agent: agent_7, tick: 619}
  task_67: {agent: agent_7, tick: 178}
  task_68: {agent: agent_9, tick: 114}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_3, tick: 736}
  task_71: {agent: agent_6, tick: 704}
  task_72: {agent: agent_1, tick: 519}
  task_73: {agent: agent_6, tick: 511}
  task_74: {agent: agent_5, tick: 214}
  task_75: {agent: agent_5, tick: 528}
  task_76: {agent: agent_4, tick: 140}
  task_77: {agent: agent_6, tick: 346}
  task_78: {agent: agent_2, tick: 352}
  task_79: {agent: agent_4, tick: 177}
  task_80: {agent: agent_3, tick: 691}
  task_81: {agent: agent_3, tick: 580}
  task_82: {agent: agent_3, tick: 397}
  task_83: {agent: agent_3, tick: 342}
  task_84: {agent: agent_4, tick: 73}
  task_85: {agent: agent_4, tick: 779}
  task_86: {agent: agent_8, tick: 604}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_3, tick: 624}
  task_89: {agent: agent_2, tick: 237}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 183}
  task_92: {agent: agent_6, tick: 761}
  task_93: {agent: agent_5, tick: 64}
  task_94: {agent: agent_5, tick: 480}
  task_95: {agent: agent_5, tick: 787}
  task_96: {agent: agent_0, tick: 150}
  task_97: {agent: agent_5, tick: 569}
  task_98: {agent: agent_8, tick: 449}
  task_99: {agent: agent_8, tick: 571}
wall_time_s: 0.34821027
