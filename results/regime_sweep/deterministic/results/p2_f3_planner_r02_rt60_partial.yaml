mission: problem_2
approach: planner
seed: 123002
makespan_ticks: 908
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_3, tick: 335, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_8, tick: 720, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 863}
  task_1: {agent: agent_1, tick: 548}
  task_2: {agent: agent_2, tick: 907}
  task_3: {agent: agent_6, tick: 436}
  task_4: {agent: agent_7, tick: 551}
  task_5: {agent: agent_2, tick: 644}
  task_6: {agent: agent_7, tick: 326}
  task_7: {agent: agent_1, tick: 626}
  task_8: {agent: agent_0, tick: 284}
  task_9: {agent: agent_9, tick: 598}
  task_10: {agent: agent_7, tick: 644}
  task_11: {agent: agent_4, tick: 453}
  task_12: {agent: agent_8, tick: 880}
  task_13: {agent: agent_4, tick: 318}
  task_14: {agent: agent_2, tick: 263}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_8, tick: 584}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_4, tick: 579}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_8, tick: 538}
  task_21: {agent: agent_3, tick: 475}
  task_22: {agent: agent_0, tick: 698}
  task_23: {agent: agent_1, tick: 487}
  task_24: {agent: agent_7, tick: 492}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_5, tick: 548}
  task_29: {agent: agent_8, tick: 469}
  task_30: {agent: agent_4, tick: 287}
  task_31: {agent: agent_1, tick: 325}
  task_32: {agent: agent_3, tick: 610}
  task_33: {agent: agent_6, tick: 902}
  task_34: {agent: agent_4, tick: 828}
  task_35: {agent: agent_5, tick: 706}
  task_36: {agent: agent_4, tick: 679}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_5, tick: 496}
  task_39: {agent: agent_2, tick: 459}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_9, tick: 716}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_9, tick: 299}
  task_44: {agent: agent_5, tick: 902}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_1, tick: 285}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 263}
  task_49: {agent: agent_3, tick: 573}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_8, tick: 657}
  task_52: {agent: agent_8, tick: 684}
  task_53: {agent: agent_4, tick: 702}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 675}
  task_56: {agent: agent_4, tick: 500}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_0, tick: 607}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_1, tick: 665}
  task_63: {agent: agent_9, tick: 535}
  task_64: {agent: agent_5, tick: 318}
  task_65: {agent: agent_6, tick: 578}
  task_66: {agent: agent_9, tick: 441}
  task_67: {agent: agent_9, tick: 676}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_8, tick: 617}
  task_70: {agent: agent_5, tick: 571}
  task_71: {agent: agent_0, tick: 532}
  task_72: {agent: agent_7, tick: 869}
  task_73: {agent: agent_8, tick: 830}
  task_74: {agent: agent_4, tick: 887}
  task_75: {agent: agent_5, tick: 821}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 328}
  task_78: {agent: agent_2, tick: 539}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_8, tick: 324}
  task_81: {agent: agent_6, tick: 540}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_6, tick: 677}
  task_84: {agent: agent_6, tick: 662}
  task_85: {agent: agent_4, tick: 642}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_6, tick: 516}
  task_89: {agent: agent_6, tick: 328}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_0, tick: 473}
  task_92: {agent: agent_0, tick: 896}
  task_93: {agent: agent_2, tick: 845}
  task_94: {agent: agent_2, tick: 692}
  task_95: {agent: agent_3, tick: 682}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_1, tick: 423}
  task_98: {agent: agent_3, tick: 829}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.422103092
