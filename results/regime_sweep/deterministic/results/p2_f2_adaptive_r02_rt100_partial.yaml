mission: problem_2
approach: adaptive
seed: 122002
makespan_ticks: 785
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 181, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_9, tick: 491, repaired_by: agents, cause: injected, kind: partial, capability: camera}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 456}
  task_1: {agent: agent_1, tick: 161}
  task_2: {agent: agent_6, tick: 487}
  task_3: {agent: agent_5, tick: 131}
  task_4: {agent: agent_9, tick: 346}
  task_5: {agent: agent_6, tick: 451}
  task_6: {agent: agent_0, tick: 431}
  task_7: {agent: agent_7, tick: 134}
  task_8: {agent: agent_0, tick: 328}
  task_9: {agent: agent_0, tick: 263}
  task_10: {agent: agent_7, tick: 507}
  task_11: {agent: agent_5, tick: 362}
  task_12: {agent: agent_6, tick: 139}
  task_13: {agent: agent_9, tick: 208}
  task_14: {agent: agent_2, tick: 248}
  task_15: {agent: agent_3, tick: 381}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 482}
  task_18: {agent: agent_4, tick: 161}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_0, tick: 697}
  task_21: {agent: agent_5, tick: 464}
  task_22: {agent: agent_4, tick: 322}
  task_23: {agent: agent_7, tick: 357}
  task_24: {agent: agent_1, tick: 366}
  task_25: {agent: agent_5, tick: 543}
  task_26: {agent: agent_0, tick: 607}
  task_27: {agent: agent_5, tick: 557}
  task_28: {agent: agent_2, tick: 465}
  task_29: {agent: agent_3, tick: 313}
  task_30: {agent: agent_6, tick: 356}
  task_31: {agent: agent_1, tick: 211}
  task_32: {agent: agent_3, tick: 612}
  task_33: {agent: agent_6, tick: 205}
  task_34: {agent: agent_4, tick: 260}
  task_35: {agent: agent_4, tick: 494}
  task_36: {agent: agent_4, tick: 421}
  task_37: {agent: agent_9, tick: 411}
  task_38: {agent: agent_2, tick: 506}
  task_39: {agent: agent_6, tick: 89}
  task_40: {agent: agent_2, tick: 295}
  task_41: {agent: agent_0, tick: 99}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 473}
  task_44: {agent: agent_8, tick: 199}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 407}
  task_47: {agent: agent_3, tick: 180}
  task_48: {agent: agent_9, tick: 161}
  task_49: {agent: agent_3, tick: 525}
  task_50: {agent: agent_3, tick: 559}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_9, tick: 248}
  task_54: {agent: agent_7, tick: 197}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_5, tick: 409}
  task_57: {agent: agent_5, tick: 233}
  task_58: {agent: agent_5, tick: 200}
  task_59: {agent: agent_6, tick: 274}
  task_60: {agent: agent_9, tick: 314}
  task_61: {agent: agent_8, tick: 598}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 110}
  task_64: {agent: agent_5, tick: 315}
  task_65: {agent: agent_2, tick: 565}
  task_66: {agent: agent_9, tick: 566}
  task_67: {agent: agent_7, tick: 81}
  task_68: {agent: agent_1, tick: 272}
  task_69: {agent: agent_8, tick: 106}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 784}
  task_72: {agent: agent_8, tick: 129}
  task_73: {agent: agent_9, tick: 470}
  task_74: {agent: agent_4, tick: 546}
  task_75: {agent: agent_4, tick: 211}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 113}
  task_78: {agent: agent_2, tick: 380}
  task_79: {agent: agent_5, tick: 93}
  task_80: {agent: agent_8, tick: 336}
  task_81: {agent: agent_8, tick: 355}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_3, tick: 597}
  task_84: {agent: agent_2, tick: 187}
  task_85: {agent: agent_4, tick: 383}
  task_86: {agent: agent_4, tick: 707}
  task_87: {agent: agent_0, tick: 534}
  task_88: {agent: agent_2, tick: 615}
  task_89: {agent: agent_3, tick: 265}
  task_90: {agent: agent_3, tick: 459}
  task_91: {agent: agent_9, tick: 141}
  task_92: {agent: agent_8, tick: 527}
  task_93: {agent: agent_5, tick: 609}
  task_94: {agent: agent_4, tick: 469}
  task_95: {agent: agent_4, tick: 739}
  task_96: {agent: agent_1, tick: 552}
  task_97: {agent: agent_7, tick: 293}
  task_98: {agent: agent_8, tick: 422}
  task_99: {agent: agent_4, tick: 675}
wall_time_s: 0.13695076
