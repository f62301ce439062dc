mission: problem_2
approach: planner
seed: 122026
makespan_ticks: 736
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_4, tick: 515, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 255}
  task_1: {agent: agent_9, tick: 290}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_5, tick: 512}
  task_4: {agent: agent_7, tick: 606}
  task_5: {agent: agent_2, tick: 511}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_7, tick: 265}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 326}
  task_10: {agent: agent_9, tick: 574}
  task_11: {agent: agent_3, tick: 449}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_3, tick: 480}
  task_14: {agent: agent_5, tick: 446}
  task_15: {agent: agent_3, tick: 666}
  task_16: {agent: agent_8, tick: 447}
  task_17: {agent: agent_9, tick: 419}
  task_18: {agent: agent_4, tick: 290}
  task_19: {agent: agent_5, tick: 713}
  task_20: {agent: agent_0, tick: 481}
  task_21: {agent: agent_3, tick: 564}
  task_22: {agent: agent_4, tick: 348}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_7, tick: 397}
  task_25: {agent: agent_2, tick: 718}
  task_26: {agent: agent_6, tick: 335}
  task_27: {agent: agent_8, tick: 264}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_2, tick: 652}
  task_31: {agent: agent_1, tick: 397}
  task_32: {agent: agent_3, tick: 618}
  task_33: {agent: agent_2, tick: 291}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_4, tick: 229}
  task_37: {agent: agent_0, tick: 214}
  task_38: {agent: agent_6, tick: 619}
  task_39: {agent: agent_6, tick: 215}
  task_40: {agent: agent_6, tick: 671}
  task_41: {agent: agent_1, tick: 220}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_0, tick: 563}
  task_44: {agent: agent_8, tick: 731}
  task_45: {agent: agent_0, tick: 733}
  task_46: {agent: agent_9, tick: 259}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_4, tick: 502}
  task_49: {agent: agent_8, tick: 232}
  task_50: {agent: agent_8, tick: 299}
  task_51: {agent: agent_0, tick: 269}
  task_52: {agent: agent_0, tick: 250}
  task_53: {agent: agent_3, tick: 341}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_3, tick: 275}
  task_56: {agent: agent_4, tick: 470}
  task_57: {agent: agent_2, tick: 419}
  task_58: {agent: agent_8, tick: 567}
  task_59: {agent: agent_6, tick: 735}
  task_60: {agent: agent_0, tick: 388}
  task_61: {agent: agent_4, tick: 733}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_7, tick: 563}
  task_64: {agent: agent_2, tick: 607}
  task_65: {agent: agent_6, tick: 478}
  task_66: {agent: agent_9, tick: 363}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_9, tick: 479}
  task_69: {agent: agent_5, tick: 554}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_0, tick: 313}
  task_73: {agent: agent_6, tick: 295}
  task_74: {agent: agent_3, tick: 397}
  task_75: {agent: agent_3, tick: 325}
  task_76: {agent: agent_8, tick: 382}
  task_77: {agent: agent_6, tick: 408}
  task_78: {agent: agent_2, tick: 375}
  task_79: {agent: agent_5, tick: 474}
  task_80: {agent: agent_5, tick: 335}
  task_81: {agent: agent_6, tick: 504}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_4, tick: 653}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_4, tick: 410}
  task_86: {agent: agent_5, tick: 392}
  task_87: {agent: agent_0, tick: 642}
  task_88: {agent: agent_6, tick: 552}
  task_89: {agent: agent_4, tick: 613}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 562}
  task_95: {agent: agent_8, tick: 643}
  task_96: {agent: agent_1, tick: 598}
  task_97: {agent: agent_1, tick: 696}
  task_98: {agent: agent_3, tick: 734}
  task_99: {agent: agent_5, tick: 638}
wall_time_s: 0.400420553
