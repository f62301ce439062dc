mission: problem_2
approach: planner
seed: 122002
makespan_ticks: 805
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 323, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 753}
  task_1: {agent: agent_1, tick: 161}
  task_2: {agent: agent_3, tick: 471}
  task_3: {agent: agent_5, tick: 131}
  task_4: {agent: agent_1, tick: 496}
  task_5: {agent: agent_2, tick: 548}
  task_6: {agent: agent_7, tick: 639}
  task_7: {agent: agent_7, tick: 134}
  task_8: {agent: agent_0, tick: 704}
  task_9: {agent: agent_1, tick: 654}
  task_10: {agent: agent_1, tick: 282}
  task_11: {agent: agent_8, tick: 590}
  task_12: {agent: agent_6, tick: 139}
  task_13: {agent: agent_8, tick: 425}
  task_14: {agent: agent_5, tick: 449}
  task_15: {agent: agent_8, tick: 803}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 245}
  task_18: {agent: agent_4, tick: 161}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_0, tick: 406}
  task_21: {agent: agent_8, tick: 480}
  task_22: {agent: agent_9, tick: 283}
  task_23: {agent: agent_7, tick: 476}
  task_24: {agent: agent_7, tick: 549}
  task_25: {agent: agent_2, tick: 281}
  task_26: {agent: agent_3, tick: 245}
  task_27: {agent: agent_5, tick: 310}
  task_28: {agent: agent_2, tick: 804}
  task_29: {agent: agent_4, tick: 794}
  task_30: {agent: agent_4, tick: 409}
  task_31: {agent: agent_8, tick: 549}
  task_32: {agent: agent_5, tick: 294}
  task_33: {agent: agent_2, tick: 742}
  task_34: {agent: agent_8, tick: 640}
  task_35: {agent: agent_4, tick: 209}
  task_36: {agent: agent_3, tick: 513}
  task_37: {agent: agent_0, tick: 457}
  task_38: {agent: agent_5, tick: 489}
  task_39: {agent: agent_6, tick: 89}
  task_40: {agent: agent_2, tick: 683}
  task_41: {agent: agent_0, tick: 99}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 250}
  task_44: {agent: agent_8, tick: 207}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_1, tick: 459}
  task_47: {agent: agent_3, tick: 180}
  task_48: {agent: agent_9, tick: 161}
  task_49: {agent: agent_4, tick: 494}
  task_50: {agent: agent_5, tick: 360}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_9, tick: 216}
  task_54: {agent: agent_1, tick: 769}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_8, tick: 524}
  task_57: {agent: agent_4, tick: 267}
  task_58: {agent: agent_5, tick: 233}
  task_59: {agent: agent_2, tick: 649}
  task_60: {agent: agent_8, tick: 710}
  task_61: {agent: agent_0, tick: 756}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 110}
  task_64: {agent: agent_5, tick: 710}
  task_65: {agent: agent_3, tick: 715}
  task_66: {agent: agent_1, tick: 547}
  task_67: {agent: agent_7, tick: 81}
  task_68: {agent: agent_7, tick: 684}
  task_69: {agent: agent_8, tick: 106}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 624}
  task_72: {agent: agent_8, tick: 129}
  task_73: {agent: agent_0, tick: 515}
  task_74: {agent: agent_5, tick: 803}
  task_75: {agent: agent_3, tick: 560}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 113}
  task_78: {agent: agent_3, tick: 315}
  task_79: {agent: agent_5, tick: 93}
  task_80: {agent: agent_4, tick: 678}
  task_81: {agent: agent_0, tick: 306}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_8, tick: 760}
  task_84: {agent: agent_2, tick: 235}
  task_85: {agent: agent_3, tick: 445}
  task_86: {agent: agent_8, tick: 289}
  task_87: {agent: agent_7, tick: 369}
  task_88: {agent: agent_4, tick: 721}
  task_89: {agent: agent_3, tick: 664}
  task_90: {agent: agent_2, tick: 386}
  task_91: {agent: agent_9, tick: 141}
  task_92: {agent: agent_4, tick: 561}
  task_93: {agent: agent_2, tick: 453}
  task_94: {agent: agent_5, tick: 752}
  task_95: {agent: agent_5, tick: 590}
  task_96: {agent: agent_7, tick: 786}
  task_97: {agent: agent_1, tick: 406}
  task_98: {agent: agent_3, tick: 802}
  task_99: {agent: agent_5, tick: 563}
wall_time_s: 0.359088939
