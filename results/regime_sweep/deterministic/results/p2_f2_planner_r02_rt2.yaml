mission: problem_2
approach: planner
seed: 122002
makespan_ticks: 798
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 319, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 416}
  task_1: {agent: agent_1, tick: 161}
  task_2: {agent: agent_5, tick: 733}
  task_3: {agent: agent_5, tick: 131}
  task_4: {agent: agent_7, tick: 706}
  task_5: {agent: agent_2, tick: 694}
  task_6: {agent: agent_1, tick: 681}
  task_7: {agent: agent_7, tick: 134}
  task_8: {agent: agent_8, tick: 517}
  task_9: {agent: agent_1, tick: 387}
  task_10: {agent: agent_1, tick: 279}
  task_11: {agent: agent_8, tick: 721}
  task_12: {agent: agent_6, tick: 139}
  task_13: {agent: agent_4, tick: 425}
  task_14: {agent: agent_2, tick: 516}
  task_15: {agent: agent_8, tick: 436}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 242}
  task_18: {agent: agent_4, tick: 161}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_4, tick: 797}
  task_21: {agent: agent_8, tick: 665}
  task_22: {agent: agent_9, tick: 280}
  task_23: {agent: agent_1, tick: 517}
  task_24: {agent: agent_1, tick: 591}
  task_25: {agent: agent_2, tick: 232}
  task_26: {agent: agent_3, tick: 242}
  task_27: {agent: agent_5, tick: 277}
  task_28: {agent: agent_2, tick: 472}
  task_29: {agent: agent_0, tick: 378}
  task_30: {agent: agent_3, tick: 458}
  task_31: {agent: agent_7, tick: 538}
  task_32: {agent: agent_5, tick: 261}
  task_33: {agent: agent_3, tick: 762}
  task_34: {agent: agent_5, tick: 630}
  task_35: {agent: agent_4, tick: 206}
  task_36: {agent: agent_8, tick: 760}
  task_37: {agent: agent_3, tick: 790}
  task_38: {agent: agent_4, tick: 739}
  task_39: {agent: agent_6, tick: 89}
  task_40: {agent: agent_4, tick: 354}
  task_41: {agent: agent_0, tick: 99}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 247}
  task_44: {agent: agent_8, tick: 199}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 582}
  task_47: {agent: agent_3, tick: 180}
  task_48: {agent: agent_9, tick: 161}
  task_49: {agent: agent_8, tick: 569}
  task_50: {agent: agent_3, tick: 507}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_9, tick: 213}
  task_54: {agent: agent_7, tick: 656}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_5, tick: 786}
  task_57: {agent: agent_4, tick: 264}
  task_58: {agent: agent_5, tick: 200}
  task_59: {agent: agent_2, tick: 600}
  task_60: {agent: agent_3, tick: 407}
  task_61: {agent: agent_3, tick: 570}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 110}
  task_64: {agent: agent_2, tick: 786}
  task_65: {agent: agent_2, tick: 391}
  task_66: {agent: agent_1, tick: 743}
  task_67: {agent: agent_7, tick: 81}
  task_68: {agent: agent_7, tick: 763}
  task_69: {agent: agent_8, tick: 106}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 518}
  task_72: {agent: agent_8, tick: 129}
  task_73: {agent: agent_0, tick: 678}
  task_74: {agent: agent_5, tick: 689}
  task_75: {agent: agent_5, tick: 581}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 113}
  task_78: {agent: agent_3, tick: 312}
  task_79: {agent: agent_5, tick: 93}
  task_80: {agent: agent_4, tick: 607}
  task_81: {agent: agent_0, tick: 303}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_8, tick: 394}
  task_84: {agent: agent_2, tick: 187}
  task_85: {agent: agent_0, tick: 794}
  task_86: {agent: agent_8, tick: 280}
  task_87: {agent: agent_0, tick: 591}
  task_88: {agent: agent_4, tick: 651}
  task_89: {agent: agent_3, tick: 679}
  task_90: {agent: agent_2, tick: 302}
  task_91: {agent: agent_9, tick: 141}
  task_92: {agent: agent_0, tick: 454}
  task_93: {agent: agent_4, tick: 462}
  task_94: {agent: agent_2, tick: 742}
  task_95: {agent: agent_4, tick: 680}
  task_96: {agent: agent_7, tick: 406}
  task_97: {agent: agent_7, tick: 505}
  task_98: {agent: agent_5, tick: 466}
  task_99: {agent: agent_8, tick: 338}
wall_time_s: 0.326781126
