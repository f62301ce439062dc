mission: problem_2
approach: planner
seed: 122002
makespan_ticks: 995
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 418, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 943}
  task_1: {agent: agent_1, tick: 161}
  task_2: {agent: agent_3, tick: 661}
  task_3: {agent: agent_5, tick: 131}
  task_4: {agent: agent_1, tick: 686}
  task_5: {agent: agent_2, tick: 738}
  task_6: {agent: agent_7, tick: 829}
  task_7: {agent: agent_7, tick: 134}
  task_8: {agent: agent_0, tick: 894}
  task_9: {agent: agent_1, tick: 844}
  task_10: {agent: agent_1, tick: 377}
  task_11: {agent: agent_8, tick: 780}
  task_12: {agent: agent_6, tick: 139}
  task_13: {agent: agent_8, tick: 615}
  task_14: {agent: agent_5, tick: 639}
  task_15: {agent: agent_8, tick: 993}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 340}
  task_18: {agent: agent_4, tick: 161}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_0, tick: 596}
  task_21: {agent: agent_8, tick: 670}
  task_22: {agent: agent_9, tick: 378}
  task_23: {agent: agent_7, tick: 666}
  task_24: {agent: agent_7, tick: 739}
  task_25: {agent: agent_2, tick: 376}
  task_26: {agent: agent_3, tick: 340}
  task_27: {agent: agent_5, tick: 405}
  task_28: {agent: agent_2, tick: 994}
  task_29: {agent: agent_4, tick: 984}
  task_30: {agent: agent_4, tick: 599}
  task_31: {agent: agent_8, tick: 739}
  task_32: {agent: agent_5, tick: 389}
  task_33: {agent: agent_2, tick: 932}
  task_34: {agent: agent_8, tick: 830}
  task_35: {agent: agent_4, tick: 304}
  task_36: {agent: agent_3, tick: 703}
  task_37: {agent: agent_0, tick: 647}
  task_38: {agent: agent_5, tick: 679}
  task_39: {agent: agent_6, tick: 89}
  task_40: {agent: agent_2, tick: 873}
  task_41: {agent: agent_0, tick: 99}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 345}
  task_44: {agent: agent_8, tick: 302}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_1, tick: 649}
  task_47: {agent: agent_3, tick: 180}
  task_48: {agent: agent_9, tick: 161}
  task_49: {agent: agent_4, tick: 684}
  task_50: {agent: agent_5, tick: 550}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_9, tick: 311}
  task_54: {agent: agent_1, tick: 959}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_8, tick: 714}
  task_57: {agent: agent_4, tick: 362}
  task_58: {agent: agent_5, tick: 328}
  task_59: {agent: agent_2, tick: 839}
  task_60: {agent: agent_8, tick: 900}
  task_61: {agent: agent_0, tick: 946}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 110}
  task_64: {agent: agent_5, tick: 900}
  task_65: {agent: agent_3, tick: 905}
  task_66: {agent: agent_1, tick: 737}
  task_67: {agent: agent_7, tick: 81}
  task_68: {agent: agent_7, tick: 874}
  task_69: {agent: agent_8, tick: 106}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 814}
  task_72: {agent: agent_8, tick: 129}
  task_73: {agent: agent_0, tick: 705}
  task_74: {agent: agent_5, tick: 993}
  task_75: {agent: agent_3, tick: 750}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 113}
  task_78: {agent: agent_3, tick: 410}
  task_79: {agent: agent_5, tick: 93}
  task_80: {agent: agent_4, tick: 868}
  task_81: {agent: agent_0, tick: 401}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_8, tick: 950}
  task_84: {agent: agent_2, tick: 330}
  task_85: {agent: agent_3, tick: 635}
  task_86: {agent: agent_8, tick: 384}
  task_87: {agent: agent_7, tick: 559}
  task_88: {agent: agent_4, tick: 911}
  task_89: {agent: agent_3, tick: 854}
  task_90: {agent: agent_2, tick: 576}
  task_91: {agent: agent_9, tick: 141}
  task_92: {agent: agent_4, tick: 751}
  task_93: {agent: agent_2, tick: 643}
  task_94: {agent: agent_5, tick: 942}
  task_95: {agent: agent_5, tick: 780}
  task_96: {agent: agent_7, tick: 976}
  task_97: {agent: agent_1, tick: 596}
  task_98: {agent: agent_3, tick: 992}
  task_99: {agent: agent_5, tick: 753}
wall_time_s: 0.31547203
