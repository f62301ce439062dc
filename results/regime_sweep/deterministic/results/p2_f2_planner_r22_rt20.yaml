mission: problem_2
approach: planner
seed: 122022
makespan_ticks: 859
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 186, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 358, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 853}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_2, tick: 541}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_5, tick: 600}
  task_6: {agent: agent_1, tick: 446}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 280}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 640}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_4, tick: 753}
  task_14: {agent: agent_6, tick: 248}
  task_15: {agent: agent_3, tick: 657}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_7, tick: 569}
  task_18: {agent: agent_9, tick: 796}
  task_19: {agent: agent_5, tick: 289}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_4, tick: 857}
  task_22: {agent: agent_9, tick: 731}
  task_23: {agent: agent_1, tick: 785}
  task_24: {agent: agent_9, tick: 279}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_9, tick: 618}
  task_27: {agent: agent_5, tick: 781}
  task_28: {agent: agent_6, tick: 608}
  task_29: {agent: agent_9, tick: 534}
  task_30: {agent: agent_6, tick: 803}
  task_31: {agent: agent_7, tick: 299}
  task_32: {agent: agent_3, tick: 858}
  task_33: {agent: agent_3, tick: 350}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 634}
  task_37: {agent: agent_4, tick: 650}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_3, tick: 444}
  task_40: {agent: agent_6, tick: 541}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_2, tick: 783}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 531}
  task_45: {agent: agent_4, tick: 457}
  task_46: {agent: agent_7, tick: 501}
  task_47: {agent: agent_4, tick: 603}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_3, tick: 821}
  task_50: {agent: agent_5, tick: 760}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_4, tick: 709}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_4, tick: 802}
  task_57: {agent: agent_6, tick: 443}
  task_58: {agent: agent_3, tick: 285}
  task_59: {agent: agent_2, tick: 352}
  task_60: {agent: agent_9, tick: 352}
  task_61: {agent: agent_3, tick: 764}
  task_62: {agent: agent_7, tick: 823}
  task_63: {agent: agent_1, tick: 579}
  task_64: {agent: agent_2, tick: 607}
  task_65: {agent: agent_4, tick: 355}
  task_66: {agent: agent_7, tick: 428}
  task_67: {agent: agent_7, tick: 856}
  task_68: {agent: agent_1, tick: 490}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 353}
  task_72: {agent: agent_1, tick: 353}
  task_73: {agent: agent_6, tick: 500}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_5, tick: 539}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_2, tick: 270}
  task_78: {agent: agent_2, tick: 450}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_4, tick: 310}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_2, tick: 718}
  task_83: {agent: agent_6, tick: 739}
  task_84: {agent: agent_2, tick: 846}
  task_85: {agent: agent_9, tick: 858}
  task_86: {agent: agent_3, tick: 521}
  task_87: {agent: agent_7, tick: 757}
  task_88: {agent: agent_6, tick: 677}
  task_89: {agent: agent_6, tick: 305}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 447}
  task_92: {agent: agent_3, tick: 693}
  task_93: {agent: agent_6, tick: 838}
  task_94: {agent: agent_5, tick: 682}
  task_95: {agent: agent_5, tick: 323}
  task_96: {agent: agent_1, tick: 295}
  task_97: {agent: agent_7, tick: 657}
  task_98: {agent: agent_3, tick: 601}
  task_99: {agent: agent_5, tick: 431}
wall_time_s: 0.327791353
