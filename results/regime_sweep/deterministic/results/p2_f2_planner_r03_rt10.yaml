mission: problem_2
approach: planner
seed: 122003
makespan_ticks: 775
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 250, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 398, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 571}
  task_1: {agent: agent_1, tick: 494}
  task_2: {agent: agent_4, tick: 774}
  task_3: {agent: agent_6, tick: 174}
  task_4: {agent: agent_1, tick: 679}
  task_5: {agent: agent_6, tick: 591}
  task_6: {agent: agent_7, tick: 117}
  task_7: {agent: agent_9, tick: 196}
  task_8: {agent: agent_0, tick: 722}
  task_9: {agent: agent_1, tick: 564}
  task_10: {agent: agent_1, tick: 616}
  task_11: {agent: agent_5, tick: 146}
  task_12: {agent: agent_0, tick: 81}
  task_13: {agent: agent_0, tick: 212}
  task_14: {agent: agent_5, tick: 728}
  task_15: {agent: agent_8, tick: 635}
  task_16: {agent: agent_5, tick: 771}
  task_17: {agent: agent_7, tick: 53}
  task_18: {agent: agent_0, tick: 589}
  task_19: {agent: agent_3, tick: 316}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_5, tick: 248}
  task_22: {agent: agent_4, tick: 744}
  task_23: {agent: agent_7, tick: 216}
  task_24: {agent: agent_7, tick: 356}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_6, tick: 238}
  task_27: {agent: agent_8, tick: 690}
  task_28: {agent: agent_6, tick: 61}
  task_29: {agent: agent_8, tick: 62}
  task_30: {agent: agent_5, tick: 285}
  task_31: {agent: agent_1, tick: 163}
  task_32: {agent: agent_3, tick: 546}
  task_33: {agent: agent_6, tick: 312}
  task_34: {agent: agent_4, tick: 652}
  task_35: {agent: agent_5, tick: 42}
  task_36: {agent: agent_4, tick: 685}
  task_37: {agent: agent_0, tick: 113}
  task_38: {agent: agent_5, tick: 479}
  task_39: {agent: agent_3, tick: 167}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_0, tick: 326}
  task_42: {agent: agent_2, tick: 251}
  task_43: {agent: agent_1, tick: 346}
  task_44: {agent: agent_8, tick: 167}
  task_45: {agent: agent_9, tick: 160}
  task_46: {agent: agent_1, tick: 123}
  task_47: {agent: agent_3, tick: 118}
  task_48: {agent: agent_6, tick: 677}
  task_49: {agent: agent_3, tick: 509}
  task_50: {agent: agent_3, tick: 448}
  task_51: {agent: agent_8, tick: 280}
  task_52: {agent: agent_0, tick: 149}
  task_53: {agent: agent_4, tick: 608}
  task_54: {agent: agent_1, tick: 281}
  task_55: {agent: agent_4, tick: 123}
  task_56: {agent: agent_5, tick: 193}
  task_57: {agent: agent_4, tick: 169}
  task_58: {agent: agent_8, tick: 246}
  task_59: {agent: agent_4, tick: 233}
  task_60: {agent: agent_0, tick: 495}
  task_61: {agent: agent_0, tick: 774}
  task_62: {agent: agent_9, tick: 235}
  task_63: {agent: agent_7, tick: 770}
  task_64: {agent: agent_6, tick: 445}
  task_65: {agent: agent_3, tick: 620}
  task_66: {agent: agent_1, tick: 730}
  task_67: {agent: agent_1, tick: 423}
  task_68: {agent: agent_7, tick: 681}
  task_69: {agent: agent_3, tick: 354}
  task_70: {agent: agent_5, tick: 429}
  task_71: {agent: agent_8, tick: 743}
  task_72: {agent: agent_5, tick: 697}
  task_73: {agent: agent_4, tick: 522}
  task_74: {agent: agent_5, tick: 94}
  task_75: {agent: agent_4, tick: 591}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_5, tick: 541}
  task_78: {agent: agent_5, tick: 634}
  task_79: {agent: agent_8, tick: 106}
  task_80: {agent: agent_8, tick: 463}
  task_81: {agent: agent_0, tick: 360}
  task_82: {agent: agent_4, tick: 353}
  task_83: {agent: agent_3, tick: 390}
  task_84: {agent: agent_2, tick: 177}
  task_85: {agent: agent_6, tick: 527}
  task_86: {agent: agent_3, tick: 772}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_3, tick: 669}
  task_89: {agent: agent_6, tick: 127}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_6, tick: 771}
  task_92: {agent: agent_8, tick: 671}
  task_93: {agent: agent_6, tick: 704}
  task_94: {agent: agent_6, tick: 639}
  task_95: {agent: agent_8, tick: 359}
  task_96: {agent: agent_7, tick: 582}
  task_97: {agent: agent_7, tick: 470}
  task_98: {agent: agent_8, tick: 537}
  task_99: {agent: agent_3, tick: 739}
wall_time_s: 0.309787342
