mission: problem_2
approach: planner
seed: 122002
makespan_ticks: 804
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_9, tick: 616, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 515}
  task_1: {agent: agent_1, tick: 161}
  task_2: {agent: agent_4, tick: 326}
  task_3: {agent: agent_5, tick: 131}
  task_4: {agent: agent_9, tick: 300}
  task_5: {agent: agent_4, tick: 425}
  task_6: {agent: agent_7, tick: 526}
  task_7: {agent: agent_7, tick: 134}
  task_8: {agent: agent_3, tick: 791}
  task_9: {agent: agent_1, tick: 300}
  task_10: {agent: agent_7, tick: 356}
  task_11: {agent: agent_8, tick: 462}
  task_12: {agent: agent_6, tick: 139}
  task_13: {agent: agent_4, tick: 600}
  task_14: {agent: agent_6, tick: 380}
  task_15: {agent: agent_8, tick: 718}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_5, tick: 449}
  task_18: {agent: agent_4, tick: 161}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_0, tick: 734}
  task_21: {agent: agent_8, tick: 564}
  task_22: {agent: agent_9, tick: 457}
  task_23: {agent: agent_1, tick: 430}
  task_24: {agent: agent_1, tick: 760}
  task_25: {agent: agent_6, tick: 720}
  task_26: {agent: agent_0, tick: 803}
  task_27: {agent: agent_4, tick: 720}
  task_28: {agent: agent_2, tick: 310}
  task_29: {agent: agent_8, tick: 801}
  task_30: {agent: agent_2, tick: 492}
  task_31: {agent: agent_1, tick: 470}
  task_32: {agent: agent_5, tick: 478}
  task_33: {agent: agent_2, tick: 381}
  task_34: {agent: agent_4, tick: 468}
  task_35: {agent: agent_3, tick: 406}
  task_36: {agent: agent_4, tick: 368}
  task_37: {agent: agent_3, tick: 308}
  task_38: {agent: agent_6, tick: 420}
  task_39: {agent: agent_6, tick: 89}
  task_40: {agent: agent_6, tick: 471}
  task_41: {agent: agent_0, tick: 99}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 597}
  task_44: {agent: agent_3, tick: 267}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 250}
  task_47: {agent: agent_3, tick: 180}
  task_48: {agent: agent_9, tick: 161}
  task_49: {agent: agent_3, tick: 736}
  task_50: {agent: agent_4, tick: 698}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_0, tick: 331}
  task_54: {agent: agent_9, tick: 699}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_8, tick: 509}
  task_57: {agent: agent_6, tick: 262}
  task_58: {agent: agent_5, tick: 378}
  task_59: {agent: agent_6, tick: 326}
  task_60: {agent: agent_9, tick: 366}
  task_61: {agent: agent_4, tick: 787}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 110}
  task_64: {agent: agent_6, tick: 554}
  task_65: {agent: agent_2, tick: 734}
  task_66: {agent: agent_7, tick: 746}
  task_67: {agent: agent_7, tick: 81}
  task_68: {agent: agent_9, tick: 269}
  task_69: {agent: agent_8, tick: 106}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 523}
  task_72: {agent: agent_8, tick: 129}
  task_73: {agent: agent_9, tick: 563}
  task_74: {agent: agent_4, tick: 563}
  task_75: {agent: agent_3, tick: 383}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 113}
  task_78: {agent: agent_5, tick: 304}
  task_79: {agent: agent_5, tick: 93}
  task_80: {agent: agent_5, tick: 791}
  task_81: {agent: agent_0, tick: 599}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_0, tick: 467}
  task_84: {agent: agent_2, tick: 592}
  task_85: {agent: agent_4, tick: 300}
  task_86: {agent: agent_8, tick: 302}
  task_87: {agent: agent_7, tick: 465}
  task_88: {agent: agent_2, tick: 784}
  task_89: {agent: agent_5, tick: 559}
  task_90: {agent: agent_6, tick: 790}
  task_91: {agent: agent_9, tick: 141}
  task_92: {agent: agent_0, tick: 444}
  task_93: {agent: agent_2, tick: 462}
  task_94: {agent: agent_4, tick: 512}
  task_95: {agent: agent_8, tick: 333}
  task_96: {agent: agent_9, tick: 754}
  task_97: {agent: agent_0, tick: 304}
  task_98: {agent: agent_3, tick: 564}
  task_99: {agent: agent_5, tick: 709}
wall_time_s: 0.389264864
