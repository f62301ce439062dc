mission: problem_2
approach: planner
seed: 123002
makespan_ticks: 788
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_3, tick: 295, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_8, tick: 640, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 743}
  task_1: {agent: agent_1, tick: 468}
  task_2: {agent: agent_2, tick: 787}
  task_3: {agent: agent_6, tick: 356}
  task_4: {agent: agent_7, tick: 471}
  task_5: {agent: agent_2, tick: 564}
  task_6: {agent: agent_7, tick: 286}
  task_7: {agent: agent_1, tick: 546}
  task_8: {agent: agent_0, tick: 244}
  task_9: {agent: agent_9, tick: 518}
  task_10: {agent: agent_7, tick: 564}
  task_11: {agent: agent_4, tick: 373}
  task_12: {agent: agent_8, tick: 760}
  task_13: {agent: agent_4, tick: 278}
  task_14: {agent: agent_2, tick: 223}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_8, tick: 504}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_4, tick: 499}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_8, tick: 458}
  task_21: {agent: agent_3, tick: 395}
  task_22: {agent: agent_0, tick: 618}
  task_23: {agent: agent_1, tick: 407}
  task_24: {agent: agent_7, tick: 412}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_5, tick: 468}
  task_29: {agent: agent_8, tick: 389}
  task_30: {agent: agent_4, tick: 247}
  task_31: {agent: agent_1, tick: 285}
  task_32: {agent: agent_3, tick: 530}
  task_33: {agent: agent_6, tick: 782}
  task_34: {agent: agent_4, tick: 708}
  task_35: {agent: agent_5, tick: 626}
  task_36: {agent: agent_4, tick: 599}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_5, tick: 416}
  task_39: {agent: agent_2, tick: 379}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_9, tick: 636}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_9, tick: 259}
  task_44: {agent: agent_5, tick: 782}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_1, tick: 245}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 223}
  task_49: {agent: agent_3, tick: 493}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_8, tick: 577}
  task_52: {agent: agent_8, tick: 604}
  task_53: {agent: agent_4, tick: 622}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 595}
  task_56: {agent: agent_4, tick: 420}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_0, tick: 527}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_1, tick: 585}
  task_63: {agent: agent_9, tick: 455}
  task_64: {agent: agent_5, tick: 278}
  task_65: {agent: agent_6, tick: 498}
  task_66: {agent: agent_9, tick: 361}
  task_67: {agent: agent_9, tick: 596}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_8, tick: 537}
  task_70: {agent: agent_5, tick: 491}
  task_71: {agent: agent_0, tick: 452}
  task_72: {agent: agent_7, tick: 749}
  task_73: {agent: agent_8, tick: 710}
  task_74: {agent: agent_4, tick: 767}
  task_75: {agent: agent_5, tick: 701}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 288}
  task_78: {agent: agent_2, tick: 459}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_8, tick: 284}
  task_81: {agent: agent_6, tick: 460}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_6, tick: 597}
  task_84: {agent: agent_6, tick: 582}
  task_85: {agent: agent_4, tick: 562}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_6, tick: 436}
  task_89: {agent: agent_6, tick: 288}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_0, tick: 393}
  task_92: {agent: agent_0, tick: 776}
  task_93: {agent: agent_2, tick: 725}
  task_94: {agent: agent_2, tick: 612}
  task_95: {agent: agent_3, tick: 602}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_1, tick: 343}
  task_98: {agent: agent_3, tick: 709}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.395438856
