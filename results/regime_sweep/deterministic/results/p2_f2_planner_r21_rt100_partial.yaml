mission: problem_2
approach: planner
seed: 122021
makespan_ticks: 905
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 160, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 532, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_1, tick: 463}
  task_2: {agent: agent_3, tick: 509}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_9, tick: 661}
  task_5: {agent: agent_3, tick: 415}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_5, tick: 862}
  task_10: {agent: agent_1, tick: 890}
  task_11: {agent: agent_8, tick: 717}
  task_12: {agent: agent_0, tick: 740}
  task_13: {agent: agent_9, tick: 838}
  task_14: {agent: agent_2, tick: 333}
  task_15: {agent: agent_5, tick: 417}
  task_16: {agent: agent_4, tick: 328}
  task_17: {agent: agent_7, tick: 696}
  task_18: {agent: agent_3, tick: 482}
  task_19: {agent: agent_3, tick: 824}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_5, tick: 734}
  task_22: {agent: agent_8, tick: 524}
  task_23: {agent: agent_7, tick: 502}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_6, tick: 683}
  task_29: {agent: agent_6, tick: 752}
  task_30: {agent: agent_5, tick: 675}
  task_31: {agent: agent_1, tick: 387}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_2, tick: 481}
  task_34: {agent: agent_4, tick: 904}
  task_35: {agent: agent_8, tick: 798}
  task_36: {agent: agent_8, tick: 667}
  task_37: {agent: agent_0, tick: 771}
  task_38: {agent: agent_4, tick: 766}
  task_39: {agent: agent_2, tick: 692}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_0, tick: 485}
  task_42: {agent: agent_5, tick: 380}
  task_43: {agent: agent_7, tick: 801}
  task_44: {agent: agent_4, tick: 493}
  task_45: {agent: agent_6, tick: 894}
  task_46: {agent: agent_1, tick: 431}
  task_47: {agent: agent_9, tick: 397}
  task_48: {agent: agent_9, tick: 857}
  task_49: {agent: agent_5, tick: 498}
  task_50: {agent: agent_5, tick: 532}
  task_51: {agent: agent_0, tick: 865}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_9, tick: 794}
  task_54: {agent: agent_7, tick: 848}
  task_55: {agent: agent_3, tick: 714}
  task_56: {agent: agent_5, tick: 778}
  task_57: {agent: agent_4, tick: 382}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_2, tick: 417}
  task_60: {agent: agent_6, tick: 376}
  task_61: {agent: agent_0, tick: 305}
  task_62: {agent: agent_7, tick: 350}
  task_63: {agent: agent_1, tick: 829}
  task_64: {agent: agent_6, tick: 317}
  task_65: {agent: agent_6, tick: 798}
  task_66: {agent: agent_7, tick: 742}
  task_67: {agent: agent_0, tick: 528}
  task_68: {agent: agent_1, tick: 740}
  task_69: {agent: agent_8, tick: 291}
  task_70: {agent: agent_6, tick: 839}
  task_71: {agent: agent_0, tick: 429}
  task_72: {agent: agent_1, tick: 670}
  task_73: {agent: agent_0, tick: 830}
  task_74: {agent: agent_8, tick: 777}
  task_75: {agent: agent_4, tick: 855}
  task_76: {agent: agent_8, tick: 351}
  task_77: {agent: agent_4, tick: 722}
  task_78: {agent: agent_4, tick: 458}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 290}
  task_82: {agent: agent_5, tick: 315}
  task_83: {agent: agent_6, tick: 427}
  task_84: {agent: agent_2, tick: 822}
  task_85: {agent: agent_8, tick: 466}
  task_86: {agent: agent_8, tick: 897}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_2, tick: 903}
  task_89: {agent: agent_6, tick: 503}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 742}
  task_92: {agent: agent_0, tick: 365}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_3, tick: 353}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_9, tick: 450}
  task_97: {agent: agent_1, tick: 354}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_3, tick: 897}
wall_time_s: 0.355089557
