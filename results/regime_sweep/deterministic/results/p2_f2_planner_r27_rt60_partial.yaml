mission: problem_2
approach: planner
seed: 122027
makespan_ticks: 792
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 157, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_6, tick: 413, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 734}
  task_1: {agent: agent_7, tick: 575}
  task_2: {agent: agent_5, tick: 791}
  task_3: {agent: agent_2, tick: 376}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_5, tick: 755}
  task_6: {agent: agent_1, tick: 351}
  task_7: {agent: agent_0, tick: 276}
  task_8: {agent: agent_9, tick: 625}
  task_9: {agent: agent_9, tick: 674}
  task_10: {agent: agent_9, tick: 572}
  task_11: {agent: agent_5, tick: 618}
  task_12: {agent: agent_0, tick: 361}
  task_13: {agent: agent_6, tick: 502}
  task_14: {agent: agent_2, tick: 341}
  task_15: {agent: agent_8, tick: 301}
  task_16: {agent: agent_4, tick: 638}
  task_17: {agent: agent_7, tick: 636}
  task_18: {agent: agent_6, tick: 653}
  task_19: {agent: agent_4, tick: 392}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_5, tick: 562}
  task_22: {agent: agent_6, tick: 589}
  task_23: {agent: agent_7, tick: 269}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_6, tick: 302}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 321}
  task_28: {agent: agent_4, tick: 584}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_4, tick: 791}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_4, tick: 737}
  task_33: {agent: agent_3, tick: 639}
  task_34: {agent: agent_5, tick: 700}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_5, tick: 657}
  task_37: {agent: agent_0, tick: 549}
  task_38: {agent: agent_2, tick: 789}
  task_39: {agent: agent_2, tick: 664}
  task_40: {agent: agent_4, tick: 250}
  task_41: {agent: agent_1, tick: 558}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_1, tick: 622}
  task_44: {agent: agent_3, tick: 561}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 624}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_9, tick: 708}
  task_49: {agent: agent_8, tick: 393}
  task_50: {agent: agent_8, tick: 492}
  task_51: {agent: agent_0, tick: 586}
  task_52: {agent: agent_9, tick: 374}
  task_53: {agent: agent_9, tick: 243}
  task_54: {agent: agent_7, tick: 712}
  task_55: {agent: agent_3, tick: 272}
  task_56: {agent: agent_5, tick: 506}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_2, tick: 530}
  task_60: {agent: agent_0, tick: 671}
  task_61: {agent: agent_6, tick: 784}
  task_62: {agent: agent_0, tick: 790}
  task_63: {agent: agent_7, tick: 524}
  task_64: {agent: agent_5, tick: 384}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_7, tick: 372}
  task_67: {agent: agent_0, tick: 753}
  task_68: {agent: agent_1, tick: 717}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_4, tick: 529}
  task_71: {agent: agent_6, tick: 362}
  task_72: {agent: agent_7, tick: 666}
  task_73: {agent: agent_9, tick: 337}
  task_74: {agent: agent_3, tick: 338}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 709}
  task_77: {agent: agent_2, tick: 745}
  task_78: {agent: agent_2, tick: 611}
  task_79: {agent: agent_5, tick: 305}
  task_80: {agent: agent_8, tick: 684}
  task_81: {agent: agent_8, tick: 621}
  task_82: {agent: agent_6, tick: 257}
  task_83: {agent: agent_8, tick: 778}
  task_84: {agent: agent_2, tick: 279}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_5, tick: 252}
  task_87: {agent: agent_1, tick: 289}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_3, tick: 714}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 781}
  task_92: {agent: agent_8, tick: 555}
  task_93: {agent: agent_6, tick: 406}
  task_94: {agent: agent_3, tick: 378}
  task_95: {agent: agent_4, tick: 319}
  task_96: {agent: agent_7, tick: 768}
  task_97: {agent: agent_1, tick: 779}
  task_98: {agent: agent_3, tick: 787}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.305683734
