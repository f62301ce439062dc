mission: problem_2
approach: planner
seed: 122022
makespan_ticks: 839
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 186, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 348, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 833}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_2, tick: 521}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_5, tick: 580}
  task_6: {agent: agent_1, tick: 426}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 270}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 620}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_4, tick: 733}
  task_14: {agent: agent_6, tick: 238}
  task_15: {agent: agent_3, tick: 637}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_7, tick: 549}
  task_18: {agent: agent_9, tick: 776}
  task_19: {agent: agent_5, tick: 279}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_4, tick: 837}
  task_22: {agent: agent_9, tick: 711}
  task_23: {agent: agent_1, tick: 765}
  task_24: {agent: agent_9, tick: 269}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_9, tick: 598}
  task_27: {agent: agent_5, tick: 761}
  task_28: {agent: agent_6, tick: 588}
  task_29: {agent: agent_9, tick: 514}
  task_30: {agent: agent_6, tick: 783}
  task_31: {agent: agent_7, tick: 289}
  task_32: {agent: agent_3, tick: 838}
  task_33: {agent: agent_3, tick: 340}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 614}
  task_37: {agent: agent_4, tick: 630}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_3, tick: 424}
  task_40: {agent: agent_6, tick: 521}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_2, tick: 763}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 511}
  task_45: {agent: agent_4, tick: 437}
  task_46: {agent: agent_7, tick: 481}
  task_47: {agent: agent_4, tick: 583}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_3, tick: 801}
  task_50: {agent: agent_5, tick: 740}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_4, tick: 689}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_4, tick: 782}
  task_57: {agent: agent_6, tick: 423}
  task_58: {agent: agent_3, tick: 275}
  task_59: {agent: agent_2, tick: 342}
  task_60: {agent: agent_9, tick: 342}
  task_61: {agent: agent_3, tick: 744}
  task_62: {agent: agent_7, tick: 803}
  task_63: {agent: agent_1, tick: 559}
  task_64: {agent: agent_2, tick: 587}
  task_65: {agent: agent_4, tick: 345}
  task_66: {agent: agent_7, tick: 408}
  task_67: {agent: agent_7, tick: 836}
  task_68: {agent: agent_1, tick: 470}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 343}
  task_72: {agent: agent_1, tick: 343}
  task_73: {agent: agent_6, tick: 480}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_5, tick: 519}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_2, tick: 260}
  task_78: {agent: agent_2, tick: 430}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_4, tick: 300}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_2, tick: 698}
  task_83: {agent: agent_6, tick: 719}
  task_84: {agent: agent_2, tick: 826}
  task_85: {agent: agent_9, tick: 838}
  task_86: {agent: agent_3, tick: 501}
  task_87: {agent: agent_7, tick: 737}
  task_88: {agent: agent_6, tick: 657}
  task_89: {agent: agent_6, tick: 295}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 427}
  task_92: {agent: agent_3, tick: 673}
  task_93: {agent: agent_6, tick: 818}
  task_94: {agent: agent_5, tick: 662}
  task_95: {agent: agent_5, tick: 313}
  task_96: {agent: agent_1, tick: 285}
  task_97: {agent: agent_7, tick: 637}
  task_98: {agent: agent_3, tick: 581}
  task_99: {agent: agent_5, tick: 411}
wall_time_s: 0.335519286
