mission: problem_2
approach: planner
seed: 122008
makespan_ticks: 707
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_6, tick: 415, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 327}
  task_1: {agent: agent_7, tick: 654}
  task_2: {agent: agent_2, tick: 665}
  task_3: {agent: agent_6, tick: 531}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_2, tick: 629}
  task_6: {agent: agent_0, tick: 233}
  task_7: {agent: agent_7, tick: 366}
  task_8: {agent: agent_9, tick: 485}
  task_9: {agent: agent_1, tick: 312}
  task_10: {agent: agent_1, tick: 364}
  task_11: {agent: agent_3, tick: 223}
  task_12: {agent: agent_6, tick: 202}
  task_13: {agent: agent_9, tick: 219}
  task_14: {agent: agent_6, tick: 259}
  task_15: {agent: agent_8, tick: 391}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_7, tick: 613}
  task_18: {agent: agent_8, tick: 536}
  task_19: {agent: agent_4, tick: 532}
  task_20: {agent: agent_6, tick: 318}
  task_21: {agent: agent_3, tick: 325}
  task_22: {agent: agent_3, tick: 684}
  task_23: {agent: agent_0, tick: 409}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_9, tick: 671}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_6, tick: 433}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_0, tick: 332}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_5, tick: 705}
  task_35: {agent: agent_3, tick: 373}
  task_36: {agent: agent_8, tick: 566}
  task_37: {agent: agent_3, tick: 528}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_3, tick: 481}
  task_40: {agent: agent_6, tick: 486}
  task_41: {agent: agent_0, tick: 706}
  task_42: {agent: agent_2, tick: 311}
  task_43: {agent: agent_7, tick: 329}
  task_44: {agent: agent_4, tick: 293}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 545}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_9, tick: 238}
  task_49: {agent: agent_5, tick: 294}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_9, tick: 362}
  task_52: {agent: agent_4, tick: 232}
  task_53: {agent: agent_8, tick: 590}
  task_54: {agent: agent_1, tick: 512}
  task_55: {agent: agent_8, tick: 660}
  task_56: {agent: agent_3, tick: 270}
  task_57: {agent: agent_5, tick: 518}
  task_58: {agent: agent_5, tick: 573}
  task_59: {agent: agent_2, tick: 535}
  task_60: {agent: agent_0, tick: 286}
  task_61: {agent: agent_9, tick: 537}
  task_62: {agent: agent_7, tick: 253}
  task_63: {agent: agent_1, tick: 248}
  task_64: {agent: agent_2, tick: 185}
  task_65: {agent: agent_5, tick: 172}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_1, tick: 173}
  task_68: {agent: agent_0, tick: 571}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 627}
  task_71: {agent: agent_9, tick: 307}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_5, tick: 655}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_6, tick: 384}
  task_78: {agent: agent_4, tick: 363}
  task_79: {agent: agent_8, tick: 693}
  task_80: {agent: agent_4, tick: 694}
  task_81: {agent: agent_4, tick: 631}
  task_82: {agent: agent_2, tick: 357}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_2, tick: 423}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_4, tick: 452}
  task_87: {agent: agent_0, tick: 514}
  task_88: {agent: agent_6, tick: 684}
  task_89: {agent: agent_6, tick: 592}
  task_90: {agent: agent_5, tick: 372}
  task_91: {agent: agent_0, tick: 640}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_3, tick: 614}
  task_95: {agent: agent_8, tick: 207}
  task_96: {agent: agent_1, tick: 567}
  task_97: {agent: agent_7, tick: 492}
  task_98: {agent: agent_4, tick: 593}
  task_99: {agent: agent_8, tick: 270}
wall_time_s: 0.347630251
