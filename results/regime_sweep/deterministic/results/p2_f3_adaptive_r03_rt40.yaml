mission: problem_2
approach: adaptive
seed: 123003
makespan_ticks: 868
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 445, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_8, tick: 640, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 744, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 1, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 81}
  task_1: {agent: agent_1, tick: 147}
  task_2: {agent: agent_6, tick: 339}
  task_3: {agent: agent_3, tick: 278}
  task_4: {agent: agent_7, tick: 172}
  task_5: {agent: agent_3, tick: 178}
  task_6: {agent: agent_9, tick: 298}
  task_7: {agent: agent_1, tick: 431}
  task_8: {agent: agent_6, tick: 192}
  task_9: {agent: agent_7, tick: 548}
  task_10: {agent: agent_7, tick: 109}
  task_11: {agent: agent_5, tick: 241}
  task_12: {agent: agent_0, tick: 104}
  task_13: {agent: agent_6, tick: 293}
  task_14: {agent: agent_2, tick: 132}
  task_15: {agent: agent_8, tick: 274}
  task_16: {agent: agent_4, tick: 273}
  task_17: {agent: agent_7, tick: 212}
  task_18: {agent: agent_0, tick: 428}
  task_19: {agent: agent_8, tick: 158}
  task_20: {agent: agent_9, tick: 218}
  task_21: {agent: agent_5, tick: 823}
  task_22: {agent: agent_0, tick: 277}
  task_23: {agent: agent_1, tick: 322}
  task_24: {agent: agent_1, tick: 249}
  task_25: {agent: agent_2, tick: 576}
  task_26: {agent: agent_9, tick: 129}
  task_27: {agent: agent_8, tick: 294}
  task_28: {agent: agent_2, tick: 247}
  task_29: {agent: agent_9, tick: 418}
  task_30: {agent: agent_6, tick: 250}
  task_31: {agent: agent_1, tick: 99}
  task_32: {agent: agent_8, tick: 586}
  task_33: {agent: agent_4, tick: 219}
  task_34: {agent: agent_5, tick: 159}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 191}
  task_37: {agent: agent_6, tick: 587}
  task_38: {agent: agent_4, tick: 71}
  task_39: {agent: agent_5, tick: 589}
  task_40: {agent: agent_6, tick: 555}
  task_41: {agent: agent_9, tick: 444}
  task_42: {agent: agent_2, tick: 458}
  task_43: {agent: agent_7, tick: 288}
  task_44: {agent: agent_5, tick: 550}
  task_45: {agent: agent_6, tick: 51}
  task_46: {agent: agent_7, tick: 387}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_6, tick: 263}
  task_49: {agent: agent_8, tick: 418}
  task_50: {agent: agent_4, tick: 430}
  task_51: {agent: agent_6, tick: 442}
  task_52: {agent: agent_6, tick: 520}
  task_53: {agent: agent_3, tick: 121}
  task_54: {agent: agent_0, tick: 59}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_5, tick: 867}
  task_57: {agent: agent_6, tick: 487}
  task_58: {agent: agent_5, tick: 373}
  task_59: {agent: agent_5, tick: 434}
  task_60: {agent: agent_0, tick: 505}
  task_61: {agent: agent_8, tick: 360}
  task_62: {agent: agent_9, tick: 478}
  task_63: {agent: agent_7, tick: 484}
  task_64: {agent: agent_6, tick: 405}
  task_65: {agent: agent_2, tick: 364}
  task_66: {agent: agent_1, tick: 469}
  task_67: {agent: agent_9, tick: 587}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_4, tick: 306}
  task_70: {agent: agent_4, tick: 135}
  task_71: {agent: agent_8, tick: 491}
  task_72: {agent: agent_7, tick: 327}
  task_73: {agent: agent_0, tick: 171}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_5, tick: 110}
  task_76: {agent: agent_8, tick: 558}
  task_77: {agent: agent_2, tick: 197}
  task_78: {agent: agent_5, tick: 515}
  task_79: {agent: agent_3, tick: 240}
  task_80: {agent: agent_3, tick: 582}
  task_81: {agent: agent_3, tick: 390}
  task_82: {agent: agent_2, tick: 59}
  task_83: {agent: agent_3, tick: 327}
  task_84: {agent: agent_4, tick: 377}
  task_85: {agent: agent_0, tick: 339}
  task_86: {agent: agent_4, tick: 117}
  task_87: {agent: agent_9, tick: 353}
  task_88: {agent: agent_3, tick: 516}
  task_89: {agent: agent_2, tick: 313}
  task_90: {agent: agent_2, tick: 544}
  task_91: {agent: agent_0, tick: 582}
  task_92: {agent: agent_9, tick: 549}
  task_93: {agent: agent_2, tick: 635}
  task_94: {agent: agent_5, tick: 287}
  task_95: {agent: agent_8, tick: 32}
  task_96: {agent: agent_1, tick: 559}
  task_97: {agent: agent_0, tick: 367}
  task_98: {agent: agent_8, tick: 218}
  task_99: {agent: agent_3, tick: 467}
wall_time_s: 0.162512052
