mission: problem_2
approach: planner
seed: 122022
makespan_ticks: 939
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 186, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 398, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 933}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_2, tick: 621}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_5, tick: 680}
  task_6: {agent: agent_1, tick: 526}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 320}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 720}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_4, tick: 833}
  task_14: {agent: agent_6, tick: 288}
  task_15: {agent: agent_3, tick: 737}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_7, tick: 649}
  task_18: {agent: agent_9, tick: 876}
  task_19: {agent: agent_5, tick: 329}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_4, tick: 937}
  task_22: {agent: agent_9, tick: 811}
  task_23: {agent: agent_1, tick: 865}
  task_24: {agent: agent_9, tick: 319}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_9, tick: 698}
  task_27: {agent: agent_5, tick: 861}
  task_28: {agent: agent_6, tick: 688}
  task_29: {agent: agent_9, tick: 614}
  task_30: {agent: agent_6, tick: 883}
  task_31: {agent: agent_7, tick: 339}
  task_32: {agent: agent_3, tick: 938}
  task_33: {agent: agent_3, tick: 390}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 714}
  task_37: {agent: agent_4, tick: 730}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_3, tick: 524}
  task_40: {agent: agent_6, tick: 621}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_2, tick: 863}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 611}
  task_45: {agent: agent_4, tick: 537}
  task_46: {agent: agent_7, tick: 581}
  task_47: {agent: agent_4, tick: 683}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_3, tick: 901}
  task_50: {agent: agent_5, tick: 840}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_4, tick: 789}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_4, tick: 882}
  task_57: {agent: agent_6, tick: 523}
  task_58: {agent: agent_3, tick: 325}
  task_59: {agent: agent_2, tick: 392}
  task_60: {agent: agent_9, tick: 392}
  task_61: {agent: agent_3, tick: 844}
  task_62: {agent: agent_7, tick: 903}
  task_63: {agent: agent_1, tick: 659}
  task_64: {agent: agent_2, tick: 687}
  task_65: {agent: agent_4, tick: 395}
  task_66: {agent: agent_7, tick: 508}
  task_67: {agent: agent_7, tick: 936}
  task_68: {agent: agent_1, tick: 570}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 393}
  task_72: {agent: agent_1, tick: 393}
  task_73: {agent: agent_6, tick: 580}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_5, tick: 619}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_2, tick: 310}
  task_78: {agent: agent_2, tick: 530}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_4, tick: 350}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_2, tick: 798}
  task_83: {agent: agent_6, tick: 819}
  task_84: {agent: agent_2, tick: 926}
  task_85: {agent: agent_9, tick: 938}
  task_86: {agent: agent_3, tick: 601}
  task_87: {agent: agent_7, tick: 837}
  task_88: {agent: agent_6, tick: 757}
  task_89: {agent: agent_6, tick: 345}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 527}
  task_92: {agent: agent_3, tick: 773}
  task_93: {agent: agent_6, tick: 918}
  task_94: {agent: agent_5, tick: 762}
  task_95: {agent: agent_5, tick: 363}
  task_96: {agent: agent_1, tick: 335}
  task_97: {agent: agent_7, tick: 737}
  task_98: {agent: agent_3, tick: 681}
  task_99: {agent: agent_5, tick: 511}
wall_time_s: 0.386889286
