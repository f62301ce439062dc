mission: problem_2
approach: planner
seed: 122025
makespan_ticks: 807
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 173, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 495, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 454}
  task_1: {agent: agent_7, tick: 469}
  task_2: {agent: agent_3, tick: 246}
  task_3: {agent: agent_4, tick: 446}
  task_4: {agent: agent_0, tick: 140}
  task_5: {agent: agent_2, tick: 458}
  task_6: {agent: agent_7, tick: 615}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_4, tick: 749}
  task_9: {agent: agent_7, tick: 737}
  task_10: {agent: agent_1, tick: 775}
  task_11: {agent: agent_3, tick: 350}
  task_12: {agent: agent_9, tick: 788}
  task_13: {agent: agent_9, tick: 130}
  task_14: {agent: agent_2, tick: 800}
  task_15: {agent: agent_5, tick: 489}
  task_16: {agent: agent_5, tick: 802}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_3, tick: 421}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 330}
  task_21: {agent: agent_5, tick: 312}
  task_22: {agent: agent_0, tick: 664}
  task_23: {agent: agent_5, tick: 137}
  task_24: {agent: agent_1, tick: 320}
  task_25: {agent: agent_6, tick: 725}
  task_26: {agent: agent_9, tick: 744}
  task_27: {agent: agent_5, tick: 567}
  task_28: {agent: agent_6, tick: 632}
  task_29: {agent: agent_0, tick: 313}
  task_30: {agent: agent_5, tick: 342}
  task_31: {agent: agent_1, tick: 170}
  task_32: {agent: agent_8, tick: 684}
  task_33: {agent: agent_2, tick: 300}
  task_34: {agent: agent_3, tick: 147}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 73}
  task_37: {agent: agent_6, tick: 273}
  task_38: {agent: agent_6, tick: 384}
  task_39: {agent: agent_6, tick: 78}
  task_40: {agent: agent_2, tick: 591}
  task_41: {agent: agent_0, tick: 258}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 645}
  task_44: {agent: agent_3, tick: 806}
  task_45: {agent: agent_6, tick: 466}
  task_46: {agent: agent_1, tick: 130}
  task_47: {agent: agent_0, tick: 406}
  task_48: {agent: agent_9, tick: 149}
  task_49: {agent: agent_5, tick: 426}
  task_50: {agent: agent_4, tick: 114}
  task_51: {agent: agent_9, tick: 373}
  task_52: {agent: agent_9, tick: 400}
  task_53: {agent: agent_3, tick: 103}
  task_54: {agent: agent_1, tick: 389}
  task_55: {agent: agent_8, tick: 779}
  task_56: {agent: agent_3, tick: 299}
  task_57: {agent: agent_4, tick: 579}
  task_58: {agent: agent_5, tick: 724}
  task_59: {agent: agent_3, tick: 755}
  task_60: {agent: agent_9, tick: 89}
  task_61: {agent: agent_4, tick: 801}
  task_62: {agent: agent_1, tick: 467}
  task_63: {agent: agent_7, tick: 302}
  task_64: {agent: agent_2, tick: 390}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_1, tick: 587}
  task_67: {agent: agent_7, tick: 86}
  task_68: {agent: agent_7, tick: 659}
  task_69: {agent: agent_8, tick: 649}
  task_70: {agent: agent_6, tick: 412}
  task_71: {agent: agent_0, tick: 112}
  task_72: {agent: agent_9, tick: 438}
  task_73: {agent: agent_0, tick: 489}
  task_74: {agent: agent_3, tick: 660}
  task_75: {agent: agent_3, tick: 86}
  task_76: {agent: agent_5, tick: 644}
  task_77: {agent: agent_6, tick: 340}
  task_78: {agent: agent_6, tick: 157}
  task_79: {agent: agent_5, tick: 751}
  task_80: {agent: agent_8, tick: 404}
  task_81: {agent: agent_8, tick: 131}
  task_82: {agent: agent_4, tick: 316}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_4, tick: 382}
  task_85: {agent: agent_3, tick: 484}
  task_86: {agent: agent_8, tick: 319}
  task_87: {agent: agent_9, tick: 610}
  task_88: {agent: agent_2, tick: 683}
  task_89: {agent: agent_2, tick: 760}
  task_90: {agent: agent_6, tick: 795}
  task_91: {agent: agent_4, tick: 69}
  task_92: {agent: agent_0, tick: 790}
  task_93: {agent: agent_4, tick: 659}
  task_94: {agent: agent_3, tick: 609}
  task_95: {agent: agent_8, tick: 103}
  task_96: {agent: agent_9, tick: 695}
  task_97: {agent: agent_7, tick: 408}
  task_98: {agent: agent_8, tick: 595}
  task_99: {agent: agent_8, tick: 286}
wall_time_s: 0.362816609
