mission: problem_2
approach: planner
seed: 122025
makespan_ticks: 887
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 173, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 535, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 494}
  task_1: {agent: agent_7, tick: 509}
  task_2: {agent: agent_3, tick: 286}
  task_3: {agent: agent_4, tick: 486}
  task_4: {agent: agent_0, tick: 140}
  task_5: {agent: agent_2, tick: 498}
  task_6: {agent: agent_7, tick: 695}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_4, tick: 829}
  task_9: {agent: agent_7, tick: 817}
  task_10: {agent: agent_1, tick: 855}
  task_11: {agent: agent_3, tick: 390}
  task_12: {agent: agent_9, tick: 868}
  task_13: {agent: agent_9, tick: 130}
  task_14: {agent: agent_2, tick: 880}
  task_15: {agent: agent_5, tick: 529}
  task_16: {agent: agent_5, tick: 882}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_3, tick: 461}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 370}
  task_21: {agent: agent_5, tick: 352}
  task_22: {agent: agent_0, tick: 744}
  task_23: {agent: agent_5, tick: 137}
  task_24: {agent: agent_1, tick: 360}
  task_25: {agent: agent_6, tick: 805}
  task_26: {agent: agent_9, tick: 824}
  task_27: {agent: agent_5, tick: 647}
  task_28: {agent: agent_6, tick: 712}
  task_29: {agent: agent_0, tick: 353}
  task_30: {agent: agent_5, tick: 382}
  task_31: {agent: agent_1, tick: 170}
  task_32: {agent: agent_8, tick: 764}
  task_33: {agent: agent_2, tick: 340}
  task_34: {agent: agent_3, tick: 147}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 73}
  task_37: {agent: agent_6, tick: 313}
  task_38: {agent: agent_6, tick: 424}
  task_39: {agent: agent_6, tick: 78}
  task_40: {agent: agent_2, tick: 671}
  task_41: {agent: agent_0, tick: 298}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 725}
  task_44: {agent: agent_3, tick: 886}
  task_45: {agent: agent_6, tick: 506}
  task_46: {agent: agent_1, tick: 130}
  task_47: {agent: agent_0, tick: 446}
  task_48: {agent: agent_9, tick: 149}
  task_49: {agent: agent_5, tick: 466}
  task_50: {agent: agent_4, tick: 114}
  task_51: {agent: agent_9, tick: 413}
  task_52: {agent: agent_9, tick: 440}
  task_53: {agent: agent_3, tick: 103}
  task_54: {agent: agent_1, tick: 429}
  task_55: {agent: agent_8, tick: 859}
  task_56: {agent: agent_3, tick: 339}
  task_57: {agent: agent_4, tick: 659}
  task_58: {agent: agent_5, tick: 804}
  task_59: {agent: agent_3, tick: 835}
  task_60: {agent: agent_9, tick: 89}
  task_61: {agent: agent_4, tick: 881}
  task_62: {agent: agent_1, tick: 507}
  task_63: {agent: agent_7, tick: 342}
  task_64: {agent: agent_2, tick: 430}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_1, tick: 667}
  task_67: {agent: agent_7, tick: 86}
  task_68: {agent: agent_7, tick: 739}
  task_69: {agent: agent_8, tick: 729}
  task_70: {agent: agent_6, tick: 452}
  task_71: {agent: agent_0, tick: 112}
  task_72: {agent: agent_9, tick: 478}
  task_73: {agent: agent_0, tick: 529}
  task_74: {agent: agent_3, tick: 740}
  task_75: {agent: agent_3, tick: 86}
  task_76: {agent: agent_5, tick: 724}
  task_77: {agent: agent_6, tick: 380}
  task_78: {agent: agent_6, tick: 157}
  task_79: {agent: agent_5, tick: 831}
  task_80: {agent: agent_8, tick: 444}
  task_81: {agent: agent_8, tick: 131}
  task_82: {agent: agent_4, tick: 356}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_4, tick: 422}
  task_85: {agent: agent_3, tick: 524}
  task_86: {agent: agent_8, tick: 359}
  task_87: {agent: agent_9, tick: 690}
  task_88: {agent: agent_2, tick: 763}
  task_89: {agent: agent_2, tick: 840}
  task_90: {agent: agent_6, tick: 875}
  task_91: {agent: agent_4, tick: 69}
  task_92: {agent: agent_0, tick: 870}
  task_93: {agent: agent_4, tick: 739}
  task_94: {agent: agent_3, tick: 689}
  task_95: {agent: agent_8, tick: 103}
  task_96: {agent: agent_9, tick: 775}
  task_97: {agent: agent_7, tick: 448}
  task_98: {agent: agent_8, tick: 675}
  task_99: {agent: agent_8, tick: 326}
wall_time_s: 0.45034332
