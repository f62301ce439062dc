mission: problem_2
approach: planner
seed: 122022
makespan_ticks: 976
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 186, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 590, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 471}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_6, tick: 509}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_4, tick: 975}
  task_6: {agent: agent_7, tick: 557}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 452}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 559}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_8, tick: 330}
  task_14: {agent: agent_2, tick: 507}
  task_15: {agent: agent_8, tick: 891}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_0, tick: 765}
  task_18: {agent: agent_6, tick: 482}
  task_19: {agent: agent_3, tick: 797}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_4, tick: 793}
  task_22: {agent: agent_4, tick: 917}
  task_23: {agent: agent_9, tick: 338}
  task_24: {agent: agent_1, tick: 810}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_4, tick: 443}
  task_27: {agent: agent_3, tick: 400}
  task_28: {agent: agent_2, tick: 776}
  task_29: {agent: agent_3, tick: 493}
  task_30: {agent: agent_4, tick: 735}
  task_31: {agent: agent_1, tick: 864}
  task_32: {agent: agent_3, tick: 414}
  task_33: {agent: agent_2, tick: 356}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 969}
  task_37: {agent: agent_6, tick: 324}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_2, tick: 841}
  task_40: {agent: agent_2, tick: 459}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_3, tick: 929}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 395}
  task_45: {agent: agent_6, tick: 954}
  task_46: {agent: agent_1, tick: 459}
  task_47: {agent: agent_6, tick: 876}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_8, tick: 971}
  task_50: {agent: agent_5, tick: 734}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_6, tick: 410}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_4, tick: 837}
  task_57: {agent: agent_6, tick: 361}
  task_58: {agent: agent_8, tick: 781}
  task_59: {agent: agent_2, tick: 426}
  task_60: {agent: agent_4, tick: 530}
  task_61: {agent: agent_0, tick: 504}
  task_62: {agent: agent_7, tick: 321}
  task_63: {agent: agent_7, tick: 409}
  task_64: {agent: agent_5, tick: 844}
  task_65: {agent: agent_5, tick: 475}
  task_66: {agent: agent_9, tick: 792}
  task_67: {agent: agent_7, tick: 456}
  task_68: {agent: agent_7, tick: 825}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_3, tick: 383}
  task_72: {agent: agent_8, tick: 402}
  task_73: {agent: agent_6, tick: 795}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_5, tick: 926}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_4, tick: 342}
  task_78: {agent: agent_2, tick: 920}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_5, tick: 430}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_3, tick: 864}
  task_83: {agent: agent_8, tick: 848}
  task_84: {agent: agent_5, tick: 559}
  task_85: {agent: agent_6, tick: 575}
  task_86: {agent: agent_3, tick: 717}
  task_87: {agent: agent_7, tick: 767}
  task_88: {agent: agent_3, tick: 556}
  task_89: {agent: agent_2, tick: 563}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 361}
  task_92: {agent: agent_3, tick: 974}
  task_93: {agent: agent_5, tick: 779}
  task_94: {agent: agent_5, tick: 886}
  task_95: {agent: agent_8, tick: 513}
  task_96: {agent: agent_1, tick: 375}
  task_97: {agent: agent_7, tick: 887}
  task_98: {agent: agent_5, tick: 342}
  task_99: {agent: agent_8, tick: 576}
wall_time_s: 0.322293371
