mission: problem_2
approach: planner
seed: 122002
makespan_ticks: 815
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 328, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 763}
  task_1: {agent: agent_1, tick: 161}
  task_2: {agent: agent_3, tick: 481}
  task_3: {agent: agent_5, tick: 131}
  task_4: {agent: agent_1, tick: 506}
  task_5: {agent: agent_2, tick: 558}
  task_6: {agent: agent_7, tick: 649}
  task_7: {agent: agent_7, tick: 134}
  task_8: {agent: agent_0, tick: 714}
  task_9: {agent: agent_1, tick: 664}
  task_10: {agent: agent_1, tick: 287}
  task_11: {agent: agent_8, tick: 600}
  task_12: {agent: agent_6, tick: 139}
  task_13: {agent: agent_8, tick: 435}
  task_14: {agent: agent_5, tick: 459}
  task_15: {agent: agent_8, tick: 813}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 250}
  task_18: {agent: agent_4, tick: 161}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_0, tick: 416}
  task_21: {agent: agent_8, tick: 490}
  task_22: {agent: agent_9, tick: 288}
  task_23: {agent: agent_7, tick: 486}
  task_24: {agent: agent_7, tick: 559}
  task_25: {agent: agent_2, tick: 286}
  task_26: {agent: agent_3, tick: 250}
  task_27: {agent: agent_5, tick: 315}
  task_28: {agent: agent_2, tick: 814}
  task_29: {agent: agent_4, tick: 804}
  task_30: {agent: agent_4, tick: 419}
  task_31: {agent: agent_8, tick: 559}
  task_32: {agent: agent_5, tick: 299}
  task_33: {agent: agent_2, tick: 752}
  task_34: {agent: agent_8, tick: 650}
  task_35: {agent: agent_4, tick: 214}
  task_36: {agent: agent_3, tick: 523}
  task_37: {agent: agent_0, tick: 467}
  task_38: {agent: agent_5, tick: 499}
  task_39: {agent: agent_6, tick: 89}
  task_40: {agent: agent_2, tick: 693}
  task_41: {agent: agent_0, tick: 99}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 255}
  task_44: {agent: agent_8, tick: 212}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_1, tick: 469}
  task_47: {agent: agent_3, tick: 180}
  task_48: {agent: agent_9, tick: 161}
  task_49: {agent: agent_4, tick: 504}
  task_50: {agent: agent_5, tick: 370}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_9, tick: 221}
  task_54: {agent: agent_1, tick: 779}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_8, tick: 534}
  task_57: {agent: agent_4, tick: 272}
  task_58: {agent: agent_5, tick: 238}
  task_59: {agent: agent_2, tick: 659}
  task_60: {agent: agent_8, tick: 720}
  task_61: {agent: agent_0, tick: 766}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 110}
  task_64: {agent: agent_5, tick: 720}
  task_65: {agent: agent_3, tick: 725}
  task_66: {agent: agent_1, tick: 557}
  task_67: {agent: agent_7, tick: 81}
  task_68: {agent: agent_7, tick: 694}
  task_69: {agent: agent_8, tick: 106}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 634}
  task_72: {agent: agent_8, tick: 129}
  task_73: {agent: agent_0, tick: 525}
  task_74: {agent: agent_5, tick: 813}
  task_75: {agent: agent_3, tick: 570}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 113}
  task_78: {agent: agent_3, tick: 320}
  task_79: {agent: agent_5, tick: 93}
  task_80: {agent: agent_4, tick: 688}
  task_81: {agent: agent_0, tick: 311}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_8, tick: 770}
  task_84: {agent: agent_2, tick: 240}
  task_85: {agent: agent_3, tick: 455}
  task_86: {agent: agent_8, tick: 294}
  task_87: {agent: agent_7, tick: 379}
  task_88: {agent: agent_4, tick: 731}
  task_89: {agent: agent_3, tick: 674}
  task_90: {agent: agent_2, tick: 396}
  task_91: {agent: agent_9, tick: 141}
  task_92: {agent: agent_4, tick: 571}
  task_93: {agent: agent_2, tick: 463}
  task_94: {agent: agent_5, tick: 762}
  task_95: {agent: agent_5, tick: 600}
  task_96: {agent: agent_7, tick: 796}
  task_97: {agent: agent_1, tick: 416}
  task_98: {agent: agent_3, tick: 812}
  task_99: {agent: agent_5, tick: 573}
wall_time_s: 0.438422213
