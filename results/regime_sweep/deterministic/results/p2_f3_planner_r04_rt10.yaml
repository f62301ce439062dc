mission: problem_2
approach: planner
seed: 123004
makespan_ticks: 846
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 193, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 551, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 705, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 516}
  task_1: {agent: agent_7, tick: 550}
  task_2: {agent: agent_6, tick: 323}
  task_3: {agent: agent_6, tick: 483}
  task_4: {agent: agent_1, tick: 392}
  task_5: {agent: agent_3, tick: 252}
  task_6: {agent: agent_7, tick: 289}
  task_7: {agent: agent_7, tick: 636}
  task_8: {agent: agent_9, tick: 256}
  task_9: {agent: agent_7, tick: 499}
  task_10: {agent: agent_9, tick: 296}
  task_11: {agent: agent_4, tick: 304}
  task_12: {agent: agent_0, tick: 619}
  task_13: {agent: agent_9, tick: 605}
  task_14: {agent: agent_6, tick: 517}
  task_15: {agent: agent_3, tick: 789}
  task_16: {agent: agent_5, tick: 56}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_0, tick: 772}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 91}
  task_21: {agent: agent_4, tick: 247}
  task_22: {agent: agent_0, tick: 422}
  task_23: {agent: agent_7, tick: 389}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_4, tick: 465}
  task_26: {agent: agent_0, tick: 244}
  task_27: {agent: agent_3, tick: 809}
  task_28: {agent: agent_3, tick: 430}
  task_29: {agent: agent_8, tick: 428}
  task_30: {agent: agent_4, tick: 390}
  task_31: {agent: agent_0, tick: 803}
  task_32: {agent: agent_3, tick: 741}
  task_33: {agent: agent_6, tick: 612}
  task_34: {agent: agent_4, tick: 819}
  task_35: {agent: agent_4, tick: 97}
  task_36: {agent: agent_4, tick: 776}
  task_37: {agent: agent_0, tick: 134}
  task_38: {agent: agent_2, tick: 477}
  task_39: {agent: agent_2, tick: 694}
  task_40: {agent: agent_6, tick: 437}
  task_41: {agent: agent_1, tick: 653}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 694}
  task_44: {agent: agent_3, tick: 540}
  task_45: {agent: agent_6, tick: 699}
  task_46: {agent: agent_1, tick: 477}
  task_47: {agent: agent_0, tick: 88}
  task_48: {agent: agent_4, tick: 403}
  task_49: {agent: agent_4, tick: 640}
  task_50: {agent: agent_4, tick: 674}
  task_51: {agent: agent_9, tick: 513}
  task_52: {agent: agent_6, tick: 402}
  task_53: {agent: agent_3, tick: 84}
  task_54: {agent: agent_7, tick: 184}
  task_55: {agent: agent_3, tick: 330}
  task_56: {agent: agent_4, tick: 350}
  task_57: {agent: agent_6, tick: 845}
  task_58: {agent: agent_8, tick: 322}
  task_59: {agent: agent_6, tick: 814}
  task_60: {agent: agent_0, tick: 330}
  task_61: {agent: agent_9, tick: 194}
  task_62: {agent: agent_1, tick: 311}
  task_63: {agent: agent_1, tick: 246}
  task_64: {agent: agent_4, tick: 146}
  task_65: {agent: agent_2, tick: 361}
  task_66: {agent: agent_1, tick: 783}
  task_67: {agent: agent_1, tick: 344}
  task_68: {agent: agent_1, tick: 448}
  task_69: {agent: agent_8, tick: 372}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 459}
  task_72: {agent: agent_1, tick: 102}
  task_73: {agent: agent_0, tick: 193}
  task_74: {agent: agent_3, tick: 140}
  task_75: {agent: agent_3, tick: 67}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 488}
  task_78: {agent: agent_2, tick: 641}
  task_79: {agent: agent_3, tick: 363}
  task_80: {agent: agent_8, tick: 169}
  task_81: {agent: agent_8, tick: 106}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_9, tick: 114}
  task_84: {agent: agent_2, tick: 301}
  task_85: {agent: agent_0, tick: 483}
  task_86: {agent: agent_5, tick: 112}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_2, tick: 410}
  task_89: {agent: agent_6, tick: 145}
  task_90: {agent: agent_4, tick: 535}
  task_91: {agent: agent_9, tick: 399}
  task_92: {agent: agent_9, tick: 700}
  task_93: {agent: agent_6, tick: 261}
  task_94: {agent: agent_3, tick: 180}
  task_95: {agent: agent_8, tick: 467}
  task_96: {agent: agent_7, tick: 800}
  task_97: {agent: agent_1, tick: 532}
  task_98: {agent: agent_3, tick: 685}
  task_99: {agent: agent_5, tick: 171}
wall_time_s: 0.357733221
