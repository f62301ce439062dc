mission: problem_2
approach: planner
seed: 122002
makespan_ticks: 875
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 358, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 823}
  task_1: {agent: agent_1, tick: 161}
  task_2: {agent: agent_3, tick: 541}
  task_3: {agent: agent_5, tick: 131}
  task_4: {agent: agent_1, tick: 566}
  task_5: {agent: agent_2, tick: 618}
  task_6: {agent: agent_7, tick: 709}
  task_7: {agent: agent_7, tick: 134}
  task_8: {agent: agent_0, tick: 774}
  task_9: {agent: agent_1, tick: 724}
  task_10: {agent: agent_1, tick: 317}
  task_11: {agent: agent_8, tick: 660}
  task_12: {agent: agent_6, tick: 139}
  task_13: {agent: agent_8, tick: 495}
  task_14: {agent: agent_5, tick: 519}
  task_15: {agent: agent_8, tick: 873}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 280}
  task_18: {agent: agent_4, tick: 161}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_0, tick: 476}
  task_21: {agent: agent_8, tick: 550}
  task_22: {agent: agent_9, tick: 318}
  task_23: {agent: agent_7, tick: 546}
  task_24: {agent: agent_7, tick: 619}
  task_25: {agent: agent_2, tick: 316}
  task_26: {agent: agent_3, tick: 280}
  task_27: {agent: agent_5, tick: 345}
  task_28: {agent: agent_2, tick: 874}
  task_29: {agent: agent_4, tick: 864}
  task_30: {agent: agent_4, tick: 479}
  task_31: {agent: agent_8, tick: 619}
  task_32: {agent: agent_5, tick: 329}
  task_33: {agent: agent_2, tick: 812}
  task_34: {agent: agent_8, tick: 710}
  task_35: {agent: agent_4, tick: 244}
  task_36: {agent: agent_3, tick: 583}
  task_37: {agent: agent_0, tick: 527}
  task_38: {agent: agent_5, tick: 559}
  task_39: {agent: agent_6, tick: 89}
  task_40: {agent: agent_2, tick: 753}
  task_41: {agent: agent_0, tick: 99}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 285}
  task_44: {agent: agent_8, tick: 242}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_1, tick: 529}
  task_47: {agent: agent_3, tick: 180}
  task_48: {agent: agent_9, tick: 161}
  task_49: {agent: agent_4, tick: 564}
  task_50: {agent: agent_5, tick: 430}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_9, tick: 251}
  task_54: {agent: agent_1, tick: 839}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_8, tick: 594}
  task_57: {agent: agent_4, tick: 302}
  task_58: {agent: agent_5, tick: 268}
  task_59: {agent: agent_2, tick: 719}
  task_60: {agent: agent_8, tick: 780}
  task_61: {agent: agent_0, tick: 826}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 110}
  task_64: {agent: agent_5, tick: 780}
  task_65: {agent: agent_3, tick: 785}
  task_66: {agent: agent_1, tick: 617}
  task_67: {agent: agent_7, tick: 81}
  task_68: {agent: agent_7, tick: 754}
  task_69: {agent: agent_8, tick: 106}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 694}
  task_72: {agent: agent_8, tick: 129}
  task_73: {agent: agent_0, tick: 585}
  task_74: {agent: agent_5, tick: 873}
  task_75: {agent: agent_3, tick: 630}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 113}
  task_78: {agent: agent_3, tick: 350}
  task_79: {agent: agent_5, tick: 93}
  task_80: {agent: agent_4, tick: 748}
  task_81: {agent: agent_0, tick: 341}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_8, tick: 830}
  task_84: {agent: agent_2, tick: 270}
  task_85: {agent: agent_3, tick: 515}
  task_86: {agent: agent_8, tick: 324}
  task_87: {agent: agent_7, tick: 439}
  task_88: {agent: agent_4, tick: 791}
  task_89: {agent: agent_3, tick: 734}
  task_90: {agent: agent_2, tick: 456}
  task_91: {agent: agent_9, tick: 141}
  task_92: {agent: agent_4, tick: 631}
  task_93: {agent: agent_2, tick: 523}
  task_94: {agent: agent_5, tick: 822}
  task_95: {agent: agent_5, tick: 660}
  task_96: {agent: agent_7, tick: 856}
  task_97: {agent: agent_1, tick: 476}
  task_98: {agent: agent_3, tick: 872}
  task_99: {agent: agent_5, tick: 633}
wall_time_s: 0.338793555
