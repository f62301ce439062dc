mission: problem_2
approach: planner
seed: 122021
makespan_ticks: 715
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 160, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 437, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_1, tick: 368}
  task_2: {agent: agent_3, tick: 414}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_9, tick: 471}
  task_5: {agent: agent_3, tick: 320}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_5, tick: 672}
  task_10: {agent: agent_1, tick: 700}
  task_11: {agent: agent_8, tick: 527}
  task_12: {agent: agent_0, tick: 550}
  task_13: {agent: agent_9, tick: 648}
  task_14: {agent: agent_2, tick: 238}
  task_15: {agent: agent_5, tick: 322}
  task_16: {agent: agent_4, tick: 233}
  task_17: {agent: agent_7, tick: 506}
  task_18: {agent: agent_3, tick: 387}
  task_19: {agent: agent_3, tick: 634}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_5, tick: 544}
  task_22: {agent: agent_8, tick: 429}
  task_23: {agent: agent_7, tick: 407}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_6, tick: 493}
  task_29: {agent: agent_6, tick: 562}
  task_30: {agent: agent_5, tick: 485}
  task_31: {agent: agent_1, tick: 292}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_2, tick: 386}
  task_34: {agent: agent_4, tick: 714}
  task_35: {agent: agent_8, tick: 608}
  task_36: {agent: agent_8, tick: 477}
  task_37: {agent: agent_0, tick: 581}
  task_38: {agent: agent_4, tick: 576}
  task_39: {agent: agent_2, tick: 502}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_0, tick: 390}
  task_42: {agent: agent_5, tick: 285}
  task_43: {agent: agent_7, tick: 611}
  task_44: {agent: agent_4, tick: 398}
  task_45: {agent: agent_6, tick: 704}
  task_46: {agent: agent_1, tick: 336}
  task_47: {agent: agent_9, tick: 302}
  task_48: {agent: agent_9, tick: 667}
  task_49: {agent: agent_5, tick: 403}
  task_50: {agent: agent_5, tick: 437}
  task_51: {agent: agent_0, tick: 675}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_9, tick: 604}
  task_54: {agent: agent_7, tick: 658}
  task_55: {agent: agent_3, tick: 524}
  task_56: {agent: agent_5, tick: 588}
  task_57: {agent: agent_4, tick: 287}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_2, tick: 322}
  task_60: {agent: agent_6, tick: 281}
  task_61: {agent: agent_0, tick: 210}
  task_62: {agent: agent_7, tick: 255}
  task_63: {agent: agent_1, tick: 639}
  task_64: {agent: agent_6, tick: 222}
  task_65: {agent: agent_6, tick: 608}
  task_66: {agent: agent_7, tick: 552}
  task_67: {agent: agent_0, tick: 433}
  task_68: {agent: agent_1, tick: 550}
  task_69: {agent: agent_8, tick: 196}
  task_70: {agent: agent_6, tick: 649}
  task_71: {agent: agent_0, tick: 334}
  task_72: {agent: agent_1, tick: 480}
  task_73: {agent: agent_0, tick: 640}
  task_74: {agent: agent_8, tick: 587}
  task_75: {agent: agent_4, tick: 665}
  task_76: {agent: agent_8, tick: 256}
  task_77: {agent: agent_4, tick: 532}
  task_78: {agent: agent_4, tick: 363}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 195}
  task_82: {agent: agent_5, tick: 220}
  task_83: {agent: agent_6, tick: 332}
  task_84: {agent: agent_2, tick: 632}
  task_85: {agent: agent_8, tick: 371}
  task_86: {agent: agent_8, tick: 707}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_2, tick: 713}
  task_89: {agent: agent_6, tick: 408}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 552}
  task_92: {agent: agent_0, tick: 270}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_3, tick: 258}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_9, tick: 355}
  task_97: {agent: agent_1, tick: 259}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_3, tick: 707}
wall_time_s: 0.363237622
