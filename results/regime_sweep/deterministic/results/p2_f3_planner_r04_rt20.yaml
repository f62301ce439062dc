mission: problem_2
approach: planner
seed: 123004
makespan_ticks: 876
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 193, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 561, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 725, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 526}
  task_1: {agent: agent_7, tick: 560}
  task_2: {agent: agent_6, tick: 333}
  task_3: {agent: agent_6, tick: 493}
  task_4: {agent: agent_1, tick: 402}
  task_5: {agent: agent_3, tick: 262}
  task_6: {agent: agent_7, tick: 299}
  task_7: {agent: agent_7, tick: 656}
  task_8: {agent: agent_9, tick: 266}
  task_9: {agent: agent_7, tick: 509}
  task_10: {agent: agent_9, tick: 306}
  task_11: {agent: agent_4, tick: 314}
  task_12: {agent: agent_0, tick: 639}
  task_13: {agent: agent_9, tick: 625}
  task_14: {agent: agent_6, tick: 527}
  task_15: {agent: agent_3, tick: 819}
  task_16: {agent: agent_5, tick: 56}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_0, tick: 802}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 91}
  task_21: {agent: agent_4, tick: 257}
  task_22: {agent: agent_0, tick: 432}
  task_23: {agent: agent_7, tick: 399}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_4, tick: 475}
  task_26: {agent: agent_0, tick: 254}
  task_27: {agent: agent_3, tick: 839}
  task_28: {agent: agent_3, tick: 440}
  task_29: {agent: agent_8, tick: 438}
  task_30: {agent: agent_4, tick: 400}
  task_31: {agent: agent_0, tick: 833}
  task_32: {agent: agent_3, tick: 771}
  task_33: {agent: agent_6, tick: 632}
  task_34: {agent: agent_4, tick: 849}
  task_35: {agent: agent_4, tick: 97}
  task_36: {agent: agent_4, tick: 806}
  task_37: {agent: agent_0, tick: 134}
  task_38: {agent: agent_2, tick: 487}
  task_39: {agent: agent_2, tick: 714}
  task_40: {agent: agent_6, tick: 447}
  task_41: {agent: agent_1, tick: 673}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 714}
  task_44: {agent: agent_3, tick: 550}
  task_45: {agent: agent_6, tick: 719}
  task_46: {agent: agent_1, tick: 487}
  task_47: {agent: agent_0, tick: 88}
  task_48: {agent: agent_4, tick: 413}
  task_49: {agent: agent_4, tick: 660}
  task_50: {agent: agent_4, tick: 694}
  task_51: {agent: agent_9, tick: 523}
  task_52: {agent: agent_6, tick: 412}
  task_53: {agent: agent_3, tick: 84}
  task_54: {agent: agent_7, tick: 184}
  task_55: {agent: agent_3, tick: 340}
  task_56: {agent: agent_4, tick: 360}
  task_57: {agent: agent_6, tick: 875}
  task_58: {agent: agent_8, tick: 332}
  task_59: {agent: agent_6, tick: 844}
  task_60: {agent: agent_0, tick: 340}
  task_61: {agent: agent_9, tick: 194}
  task_62: {agent: agent_1, tick: 321}
  task_63: {agent: agent_1, tick: 256}
  task_64: {agent: agent_4, tick: 146}
  task_65: {agent: agent_2, tick: 371}
  task_66: {agent: agent_1, tick: 813}
  task_67: {agent: agent_1, tick: 354}
  task_68: {agent: agent_1, tick: 458}
  task_69: {agent: agent_8, tick: 382}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 469}
  task_72: {agent: agent_1, tick: 102}
  task_73: {agent: agent_0, tick: 193}
  task_74: {agent: agent_3, tick: 140}
  task_75: {agent: agent_3, tick: 67}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 498}
  task_78: {agent: agent_2, tick: 661}
  task_79: {agent: agent_3, tick: 373}
  task_80: {agent: agent_8, tick: 169}
  task_81: {agent: agent_8, tick: 106}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_9, tick: 114}
  task_84: {agent: agent_2, tick: 311}
  task_85: {agent: agent_0, tick: 493}
  task_86: {agent: agent_5, tick: 112}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_2, tick: 420}
  task_89: {agent: agent_6, tick: 145}
  task_90: {agent: agent_4, tick: 545}
  task_91: {agent: agent_9, tick: 409}
  task_92: {agent: agent_9, tick: 720}
  task_93: {agent: agent_6, tick: 271}
  task_94: {agent: agent_3, tick: 180}
  task_95: {agent: agent_8, tick: 477}
  task_96: {agent: agent_7, tick: 830}
  task_97: {agent: agent_1, tick: 542}
  task_98: {agent: agent_3, tick: 705}
  task_99: {agent: agent_5, tick: 171}
wall_time_s: 0.390557419
