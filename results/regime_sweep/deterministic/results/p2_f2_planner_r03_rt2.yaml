mission: problem_2
approach: planner
seed: 122003
makespan_ticks: 786
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 250, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 390, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 758}
  task_1: {agent: agent_1, tick: 723}
  task_2: {agent: agent_4, tick: 478}
  task_3: {agent: agent_6, tick: 174}
  task_4: {agent: agent_7, tick: 675}
  task_5: {agent: agent_5, tick: 736}
  task_6: {agent: agent_7, tick: 117}
  task_7: {agent: agent_9, tick: 196}
  task_8: {agent: agent_3, tick: 513}
  task_9: {agent: agent_7, tick: 616}
  task_10: {agent: agent_7, tick: 483}
  task_11: {agent: agent_5, tick: 146}
  task_12: {agent: agent_0, tick: 81}
  task_13: {agent: agent_0, tick: 212}
  task_14: {agent: agent_6, tick: 783}
  task_15: {agent: agent_5, tick: 475}
  task_16: {agent: agent_8, tick: 518}
  task_17: {agent: agent_7, tick: 53}
  task_18: {agent: agent_0, tick: 655}
  task_19: {agent: agent_3, tick: 290}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_5, tick: 248}
  task_22: {agent: agent_0, tick: 590}
  task_23: {agent: agent_7, tick: 216}
  task_24: {agent: agent_7, tick: 348}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_6, tick: 238}
  task_27: {agent: agent_5, tick: 495}
  task_28: {agent: agent_6, tick: 61}
  task_29: {agent: agent_8, tick: 62}
  task_30: {agent: agent_5, tick: 277}
  task_31: {agent: agent_1, tick: 163}
  task_32: {agent: agent_3, tick: 379}
  task_33: {agent: agent_6, tick: 304}
  task_34: {agent: agent_4, tick: 564}
  task_35: {agent: agent_5, tick: 42}
  task_36: {agent: agent_4, tick: 520}
  task_37: {agent: agent_0, tick: 113}
  task_38: {agent: agent_6, tick: 747}
  task_39: {agent: agent_3, tick: 167}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_0, tick: 318}
  task_42: {agent: agent_2, tick: 251}
  task_43: {agent: agent_1, tick: 324}
  task_44: {agent: agent_8, tick: 167}
  task_45: {agent: agent_9, tick: 160}
  task_46: {agent: agent_1, tick: 123}
  task_47: {agent: agent_3, tick: 118}
  task_48: {agent: agent_0, tick: 702}
  task_49: {agent: agent_5, tick: 567}
  task_50: {agent: agent_3, tick: 550}
  task_51: {agent: agent_8, tick: 272}
  task_52: {agent: agent_0, tick: 149}
  task_53: {agent: agent_4, tick: 582}
  task_54: {agent: agent_1, tick: 260}
  task_55: {agent: agent_4, tick: 123}
  task_56: {agent: agent_5, tick: 193}
  task_57: {agent: agent_4, tick: 169}
  task_58: {agent: agent_8, tick: 246}
  task_59: {agent: agent_4, tick: 233}
  task_60: {agent: agent_6, tick: 451}
  task_61: {agent: agent_3, tick: 458}
  task_62: {agent: agent_9, tick: 235}
  task_63: {agent: agent_7, tick: 553}
  task_64: {agent: agent_5, tick: 668}
  task_65: {agent: agent_3, tick: 736}
  task_66: {agent: agent_1, tick: 453}
  task_67: {agent: agent_1, tick: 505}
  task_68: {agent: agent_1, tick: 599}
  task_69: {agent: agent_3, tick: 328}
  task_70: {agent: agent_4, tick: 671}
  task_71: {agent: agent_3, tick: 609}
  task_72: {agent: agent_1, tick: 776}
  task_73: {agent: agent_6, tick: 628}
  task_74: {agent: agent_5, tick: 94}
  task_75: {agent: agent_8, tick: 598}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_6, tick: 703}
  task_78: {agent: agent_6, tick: 561}
  task_79: {agent: agent_8, tick: 106}
  task_80: {agent: agent_8, tick: 426}
  task_81: {agent: agent_0, tick: 352}
  task_82: {agent: agent_4, tick: 345}
  task_83: {agent: agent_3, tick: 364}
  task_84: {agent: agent_2, tick: 177}
  task_85: {agent: agent_0, tick: 532}
  task_86: {agent: agent_4, tick: 706}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_3, tick: 785}
  task_89: {agent: agent_6, tick: 127}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 775}
  task_92: {agent: agent_3, tick: 666}
  task_93: {agent: agent_4, tick: 416}
  task_94: {agent: agent_5, tick: 785}
  task_95: {agent: agent_8, tick: 351}
  task_96: {agent: agent_7, tick: 771}
  task_97: {agent: agent_1, tick: 661}
  task_98: {agent: agent_8, tick: 723}
  task_99: {agent: agent_4, tick: 765}
wall_time_s: 0.360897267
