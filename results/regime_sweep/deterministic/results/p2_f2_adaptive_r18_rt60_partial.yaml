mission: problem_2
approach: adaptive
seed: 122018
makespan_ticks: 655
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 237, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 454, repaired_by: agents, cause: injected, kind: partial, capability: camera}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 414}
  task_1: {agent: agent_8, tick: 253}
  task_2: {agent: agent_3, tick: 195}
  task_3: {agent: agent_4, tick: 383}
  task_4: {agent: agent_9, tick: 58}
  task_5: {agent: agent_6, tick: 542}
  task_6: {agent: agent_1, tick: 595}
  task_7: {agent: agent_7, tick: 127}
  task_8: {agent: agent_9, tick: 531}
  task_9: {agent: agent_1, tick: 458}
  task_10: {agent: agent_5, tick: 654}
  task_11: {agent: agent_3, tick: 593}
  task_12: {agent: agent_0, tick: 104}
  task_13: {agent: agent_3, tick: 64}
  task_14: {agent: agent_2, tick: 277}
  task_15: {agent: agent_3, tick: 430}
  task_16: {agent: agent_4, tick: 427}
  task_17: {agent: agent_7, tick: 497}
  task_18: {agent: agent_3, tick: 266}
  task_19: {agent: agent_8, tick: 394}
  task_20: {agent: agent_6, tick: 285}
  task_21: {agent: agent_3, tick: 118}
  task_22: {agent: agent_0, tick: 376}
  task_23: {agent: agent_7, tick: 370}
  task_24: {agent: agent_7, tick: 604}
  task_25: {agent: agent_3, tick: 463}
  task_26: {agent: agent_0, tick: 199}
  task_27: {agent: agent_8, tick: 295}
  task_28: {agent: agent_6, tick: 61}
  task_29: {agent: agent_9, tick: 368}
  task_30: {agent: agent_5, tick: 93}
  task_31: {agent: agent_0, tick: 413}
  task_32: {agent: agent_8, tick: 280}
  task_33: {agent: agent_6, tick: 394}
  task_34: {agent: agent_8, tick: 196}
  task_35: {agent: agent_3, tick: 332}
  task_36: {agent: agent_3, tick: 296}
  task_37: {agent: agent_4, tick: 329}
  task_38: {agent: agent_6, tick: 321}
  task_39: {agent: agent_2, tick: 462}
  task_40: {agent: agent_2, tick: 324}
  task_41: {agent: agent_7, tick: 99}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 59}
  task_44: {agent: agent_4, tick: 602}
  task_45: {agent: agent_9, tick: 300}
  task_46: {agent: agent_1, tick: 529}
  task_47: {agent: agent_4, tick: 557}
  task_48: {agent: agent_0, tick: 633}
  task_49: {agent: agent_5, tick: 611}
  task_50: {agent: agent_3, tick: 500}
  task_51: {agent: agent_6, tick: 177}
  task_52: {agent: agent_6, tick: 204}
  task_53: {agent: agent_6, tick: 484}
  task_54: {agent: agent_0, tick: 59}
  task_55: {agent: agent_8, tick: 130}
  task_56: {agent: agent_3, tick: 162}
  task_57: {agent: agent_6, tick: 435}
  task_58: {agent: agent_4, tick: 238}
  task_59: {agent: agent_6, tick: 150}
  task_60: {agent: agent_0, tick: 285}
  task_61: {agent: agent_9, tick: 477}
  task_62: {agent: agent_1, tick: 142}
  task_63: {agent: agent_1, tick: 394}
  task_64: {agent: agent_5, tick: 160}
  task_65: {agent: agent_2, tick: 614}
  task_66: {agent: agent_7, tick: 239}
  task_67: {agent: agent_7, tick: 178}
  task_68: {agent: agent_9, tick: 114}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 515}
  task_71: {agent: agent_0, tick: 601}
  task_72: {agent: agent_7, tick: 447}
  task_73: {agent: agent_4, tick: 300}
  task_74: {agent: agent_5, tick: 214}
  task_75: {agent: agent_5, tick: 254}
  task_76: {agent: agent_4, tick: 140}
  task_77: {agent: agent_4, tick: 489}
  task_78: {agent: agent_2, tick: 409}
  task_79: {agent: agent_4, tick: 177}
  task_80: {agent: agent_8, tick: 626}
  task_81: {agent: agent_8, tick: 564}
  task_82: {agent: agent_5, tick: 519}
  task_83: {agent: agent_0, tick: 545}
  task_84: {agent: agent_4, tick: 73}
  task_85: {agent: agent_6, tick: 610}
  task_86: {agent: agent_8, tick: 524}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_2, tick: 571}
  task_89: {agent: agent_2, tick: 237}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 183}
  task_92: {agent: agent_0, tick: 522}
  task_93: {agent: agent_5, tick: 64}
  task_94: {agent: agent_5, tick: 299}
  task_95: {agent: agent_8, tick: 429}
  task_96: {agent: agent_0, tick: 150}
  task_97: {agent: agent_1, tick: 267}
  task_98: {agent: agent_5, tick: 463}
  task_99: {agent: agent_8, tick: 491}
wall_time_s: 0.123257924
