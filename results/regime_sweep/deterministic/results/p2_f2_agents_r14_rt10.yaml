mission: problem_2
approach: agents
seed: 122014
makespan_ticks: 1010
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 755, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_5, tick: 827, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 142}
  task_1: {agent: agent_1, tick: 319}
  task_2: {agent: agent_2, tick: 978}
  task_3: {agent: agent_3, tick: 273}
  task_4: {agent: agent_7, tick: 122}
  task_5: {agent: agent_5, tick: 784}
  task_6: {agent: agent_5, tick: 446}
  task_7: {agent: agent_0, tick: 26}
  task_8: {agent: agent_4, tick: 564}
  task_9: {agent: agent_1, tick: 389}
  task_10: {agent: agent_8, tick: 672}
  task_11: {agent: agent_8, tick: 977}
  task_12: {agent: agent_9, tick: 170}
  task_13: {agent: agent_8, tick: 828}
  task_14: {agent: agent_3, tick: 349}
  task_15: {agent: agent_4, tick: 403}
  task_16: {agent: agent_3, tick: 318}
  task_17: {agent: agent_7, tick: 110}
  task_18: {agent: agent_9, tick: 947}
  task_19: {agent: agent_8, tick: 254}
  task_20: {agent: agent_3, tick: 408}
  task_21: {agent: agent_8, tick: 882}
  task_22: {agent: agent_9, tick: 883}
  task_23: {agent: agent_1, tick: 146}
  task_24: {agent: agent_1, tick: 73}
  task_25: {agent: agent_2, tick: 104}
  task_26: {agent: agent_9, tick: 40}
  task_27: {agent: agent_4, tick: 276}
  task_28: {agent: agent_6, tick: 123}
  task_29: {agent: agent_8, tick: 305}
  task_30: {agent: agent_4, tick: 731}
  task_31: {agent: agent_1, tick: 212}
  task_32: {agent: agent_4, tick: 261}
  task_33: {agent: agent_3, tick: 570}
  task_34: {agent: agent_5, tick: 728}
  task_35: {agent: agent_5, tick: 547}
  task_36: {agent: agent_5, tick: 818}
  task_37: {agent: agent_9, tick: 126}
  task_38: {agent: agent_3, tick: 445}
  task_39: {agent: agent_3, tick: 630}
  task_40: {agent: agent_5, tick: 320}
  task_41: {agent: agent_8, tick: 193}
  task_42: {agent: agent_2, tick: 183}
  task_43: {agent: agent_0, tick: 84}
  task_44: {agent: agent_5, tick: 263}
  task_45: {agent: agent_6, tick: 52}
  task_46: {agent: agent_1, tick: 256}
  task_47: {agent: agent_9, tick: 266}
  task_48: {agent: agent_4, tick: 707}
  task_49: {agent: agent_4, tick: 617}
  task_50: {agent: agent_4, tick: 651}
  task_51: {agent: agent_3, tick: 125}
  task_52: {agent: agent_3, tick: 43}
  task_53: {agent: agent_3, tick: 89}
  task_54: {agent: agent_9, tick: 203}
  task_55: {agent: agent_5, tick: 517}
  task_56: {agent: agent_8, tick: 926}
  task_57: {agent: agent_5, tick: 151}
  task_58: {agent: agent_5, tick: 59}
  task_59: {agent: agent_5, tick: 120}
  task_60: {agent: agent_4, tick: 58}
  task_61: {agent: agent_4, tick: 509}
  task_62: {agent: agent_8, tick: 165}
  task_63: {agent: agent_8, tick: 611}
  task_64: {agent: agent_2, tick: 936}
  task_65: {agent: agent_6, tick: 234}
  task_66: {agent: agent_7, tick: 29}
  task_67: {agent: agent_8, tick: 536}
  task_68: {agent: agent_1, tick: 297}
  task_69: {agent: agent_3, tick: 172}
  task_70: {agent: agent_6, tick: 67}
  task_71: {agent: agent_4, tick: 253}
  task_72: {agent: agent_7, tick: 59}
  task_73: {agent: agent_9, tick: 97}
  task_74: {agent: agent_5, tick: 599}
  task_75: {agent: agent_5, tick: 679}
  task_76: {agent: agent_4, tick: 118}
  task_77: {agent: agent_3, tick: 507}
  task_78: {agent: agent_5, tick: 227}
  task_79: {agent: agent_3, tick: 17}
  task_80: {agent: agent_8, tick: 92}
  task_81: {agent: agent_8, tick: 29}
  task_82: {agent: agent_2, tick: 228}
  task_83: {agent: agent_4, tick: 299}
  task_84: {agent: agent_4, tick: 355}
  task_85: {agent: agent_9, tick: 1009}
  task_86: {agent: agent_8, tick: 355}
  task_87: {agent: agent_5, tick: 385}
  task_88: {agent: agent_6, tick: 192}
  task_89: {agent: agent_3, tick: 227}
  task_90: {agent: agent_2, tick: 72}
  task_91: {agent: agent_4, tick: 194}
  task_92: {agent: agent_4, tick: 439}
  task_93: {agent: agent_4, tick: 696}
  task_94: {agent: agent_5, tick: 639}
  task_95: {agent: agent_8, tick: 442}
  task_96: {agent: agent_9, tick: 319}
  task_97: {agent: agent_1, tick: 179}
  task_98: {agent: agent_8, tick: 510}
  task_99: {agent: agent_8, tick: 414}
wall_time_s: 0.004676245
