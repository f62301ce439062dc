mission: problem_2
approach: adaptive
seed: 122025
makespan_ticks: 710
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 173, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 455, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 1}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 414}
  task_1: {agent: agent_7, tick: 429}
  task_2: {agent: agent_3, tick: 206}
  task_3: {agent: agent_4, tick: 406}
  task_4: {agent: agent_0, tick: 140}
  task_5: {agent: agent_2, tick: 418}
  task_6: {agent: agent_9, tick: 471}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_9, tick: 675}
  task_9: {agent: agent_7, tick: 547}
  task_10: {agent: agent_7, tick: 599}
  task_11: {agent: agent_3, tick: 310}
  task_12: {agent: agent_6, tick: 709}
  task_13: {agent: agent_9, tick: 130}
  task_14: {agent: agent_6, tick: 595}
  task_15: {agent: agent_5, tick: 449}
  task_16: {agent: agent_5, tick: 579}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_3, tick: 381}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 290}
  task_21: {agent: agent_5, tick: 272}
  task_22: {agent: agent_3, tick: 502}
  task_23: {agent: agent_5, tick: 137}
  task_24: {agent: agent_1, tick: 280}
  task_25: {agent: agent_4, tick: 674}
  task_26: {agent: agent_4, tick: 506}
  task_27: {agent: agent_5, tick: 469}
  task_28: {agent: agent_6, tick: 653}
  task_29: {agent: agent_0, tick: 273}
  task_30: {agent: agent_5, tick: 302}
  task_31: {agent: agent_1, tick: 170}
  task_32: {agent: agent_8, tick: 506}
  task_33: {agent: agent_2, tick: 260}
  task_34: {agent: agent_3, tick: 147}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 73}
  task_37: {agent: agent_6, tick: 233}
  task_38: {agent: agent_6, tick: 344}
  task_39: {agent: agent_6, tick: 78}
  task_40: {agent: agent_2, tick: 493}
  task_41: {agent: agent_0, tick: 218}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_0, tick: 582}
  task_44: {agent: agent_5, tick: 641}
  task_45: {agent: agent_6, tick: 426}
  task_46: {agent: agent_1, tick: 130}
  task_47: {agent: agent_0, tick: 366}
  task_48: {agent: agent_9, tick: 149}
  task_49: {agent: agent_5, tick: 386}
  task_50: {agent: agent_4, tick: 114}
  task_51: {agent: agent_9, tick: 333}
  task_52: {agent: agent_9, tick: 360}
  task_53: {agent: agent_3, tick: 103}
  task_54: {agent: agent_1, tick: 349}
  task_55: {agent: agent_3, tick: 675}
  task_56: {agent: agent_3, tick: 259}
  task_57: {agent: agent_4, tick: 459}
  task_58: {agent: agent_8, tick: 671}
  task_59: {agent: agent_4, tick: 578}
  task_60: {agent: agent_9, tick: 89}
  task_61: {agent: agent_9, tick: 620}
  task_62: {agent: agent_1, tick: 427}
  task_63: {agent: agent_7, tick: 262}
  task_64: {agent: agent_2, tick: 350}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_0, tick: 524}
  task_67: {agent: agent_7, tick: 86}
  task_68: {agent: agent_7, tick: 470}
  task_69: {agent: agent_5, tick: 524}
  task_70: {agent: agent_6, tick: 372}
  task_71: {agent: agent_0, tick: 112}
  task_72: {agent: agent_9, tick: 398}
  task_73: {agent: agent_0, tick: 449}
  task_74: {agent: agent_3, tick: 608}
  task_75: {agent: agent_3, tick: 86}
  task_76: {agent: agent_8, tick: 573}
  task_77: {agent: agent_6, tick: 300}
  task_78: {agent: agent_6, tick: 157}
  task_79: {agent: agent_8, tick: 610}
  task_80: {agent: agent_8, tick: 364}
  task_81: {agent: agent_8, tick: 131}
  task_82: {agent: agent_4, tick: 276}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_4, tick: 342}
  task_85: {agent: agent_3, tick: 444}
  task_86: {agent: agent_8, tick: 279}
  task_87: {agent: agent_0, tick: 661}
  task_88: {agent: agent_6, tick: 478}
  task_89: {agent: agent_6, tick: 554}
  task_90: {agent: agent_2, tick: 672}
  task_91: {agent: agent_4, tick: 69}
  task_92: {agent: agent_9, tick: 549}
  task_93: {agent: agent_2, tick: 567}
  task_94: {agent: agent_3, tick: 557}
  task_95: {agent: agent_8, tick: 103}
  task_96: {agent: agent_1, tick: 541}
  task_97: {agent: agent_7, tick: 368}
  task_98: {agent: agent_8, tick: 463}
  task_99: {agent: agent_8, tick: 246}
wall_time_s: 0.2430739
