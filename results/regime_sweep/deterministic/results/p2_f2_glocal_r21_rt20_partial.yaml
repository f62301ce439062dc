mission: problem_2
approach: glocal
seed: 122021
makespan_ticks: 687
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 160, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 451, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_9, tick: 483}
  task_2: {agent: agent_3, tick: 623}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_7, tick: 510}
  task_5: {agent: agent_6, tick: 323}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_1, tick: 189}
  task_10: {agent: agent_1, tick: 325}
  task_11: {agent: agent_8, tick: 382}
  task_12: {agent: agent_3, tick: 242}
  task_13: {agent: agent_8, tick: 329}
  task_14: {agent: agent_4, tick: 354}
  task_15: {agent: agent_5, tick: 323}
  task_16: {agent: agent_3, tick: 307}
  task_17: {agent: agent_0, tick: 316}
  task_18: {agent: agent_6, tick: 207}
  task_19: {agent: agent_4, tick: 186}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_8, tick: 254}
  task_22: {agent: agent_6, tick: 265}
  task_23: {agent: agent_1, tick: 469}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_4, tick: 310}
  task_29: {agent: agent_6, tick: 601}
  task_30: {agent: agent_2, tick: 629}
  task_31: {agent: agent_7, tick: 611}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_6, tick: 488}
  task_34: {agent: agent_4, tick: 536}
  task_35: {agent: agent_8, tick: 417}
  task_36: {agent: agent_3, tick: 532}
  task_37: {agent: agent_0, tick: 412}
  task_38: {agent: agent_6, tick: 541}
  task_39: {agent: agent_2, tick: 379}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_9, tick: 198}
  task_42: {agent: agent_5, tick: 286}
  task_43: {agent: agent_7, tick: 347}
  task_44: {agent: agent_3, tick: 193}
  task_45: {agent: agent_9, tick: 304}
  task_46: {agent: agent_1, tick: 520}
  task_47: {agent: agent_8, tick: 642}
  task_48: {agent: agent_6, tick: 686}
  task_49: {agent: agent_5, tick: 404}
  task_50: {agent: agent_5, tick: 439}
  task_51: {agent: agent_9, tick: 524}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_8, tick: 439}
  task_54: {agent: agent_0, tick: 377}
  task_55: {agent: agent_8, tick: 541}
  task_56: {agent: agent_8, tick: 298}
  task_57: {agent: agent_2, tick: 503}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_6, tick: 425}
  task_60: {agent: agent_0, tick: 552}
  task_61: {agent: agent_0, tick: 185}
  task_62: {agent: agent_9, tick: 170}
  task_63: {agent: agent_1, tick: 263}
  task_64: {agent: agent_2, tick: 584}
  task_65: {agent: agent_2, tick: 224}
  task_66: {agent: agent_9, tick: 234}
  task_67: {agent: agent_1, tick: 606}
  task_68: {agent: agent_7, tick: 566}
  task_69: {agent: agent_3, tick: 395}
  task_70: {agent: agent_4, tick: 254}
  task_71: {agent: agent_9, tick: 450}
  task_72: {agent: agent_7, tick: 484}
  task_73: {agent: agent_0, tick: 471}
  task_74: {agent: agent_4, tick: 450}
  task_75: {agent: agent_8, tick: 474}
  task_76: {agent: agent_3, tick: 455}
  task_77: {agent: agent_2, tick: 318}
  task_78: {agent: agent_2, tick: 459}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 346}
  task_82: {agent: agent_2, tick: 167}
  task_83: {agent: agent_6, tick: 639}
  task_84: {agent: agent_5, tick: 213}
  task_85: {agent: agent_3, tick: 597}
  task_86: {agent: agent_4, tick: 237}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_5, tick: 553}
  task_89: {agent: agent_3, tick: 367}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 614}
  task_92: {agent: agent_0, tick: 245}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_4, tick: 490}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_7, tick: 425}
  task_97: {agent: agent_7, tick: 216}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_5, tick: 623}
wall_time_s: 0.133250581
