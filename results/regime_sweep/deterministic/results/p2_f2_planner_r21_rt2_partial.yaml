mission: problem_2
approach: planner
seed: 122021
makespan_ticks: 702
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 160, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 434, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_1, tick: 365}
  task_2: {agent: agent_3, tick: 411}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_7, tick: 470}
  task_5: {agent: agent_3, tick: 317}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_1, tick: 625}
  task_10: {agent: agent_5, tick: 669}
  task_11: {agent: agent_4, tick: 588}
  task_12: {agent: agent_9, tick: 585}
  task_13: {agent: agent_0, tick: 609}
  task_14: {agent: agent_2, tick: 235}
  task_15: {agent: agent_5, tick: 319}
  task_16: {agent: agent_4, tick: 230}
  task_17: {agent: agent_1, tick: 536}
  task_18: {agent: agent_3, tick: 384}
  task_19: {agent: agent_3, tick: 577}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_5, tick: 575}
  task_22: {agent: agent_8, tick: 426}
  task_23: {agent: agent_7, tick: 404}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_6, tick: 642}
  task_29: {agent: agent_0, tick: 485}
  task_30: {agent: agent_2, tick: 692}
  task_31: {agent: agent_1, tick: 289}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_2, tick: 383}
  task_34: {agent: agent_4, tick: 539}
  task_35: {agent: agent_8, tick: 553}
  task_36: {agent: agent_4, tick: 496}
  task_37: {agent: agent_9, tick: 616}
  task_38: {agent: agent_4, tick: 690}
  task_39: {agent: agent_2, tick: 496}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_0, tick: 365}
  task_42: {agent: agent_5, tick: 282}
  task_43: {agent: agent_7, tick: 642}
  task_44: {agent: agent_4, tick: 395}
  task_45: {agent: agent_6, tick: 571}
  task_46: {agent: agent_1, tick: 333}
  task_47: {agent: agent_9, tick: 299}
  task_48: {agent: agent_0, tick: 628}
  task_49: {agent: agent_5, tick: 400}
  task_50: {agent: agent_5, tick: 434}
  task_51: {agent: agent_0, tick: 680}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_0, tick: 565}
  task_54: {agent: agent_7, tick: 689}
  task_55: {agent: agent_8, tick: 615}
  task_56: {agent: agent_5, tick: 520}
  task_57: {agent: agent_4, tick: 284}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_2, tick: 319}
  task_60: {agent: agent_6, tick: 278}
  task_61: {agent: agent_0, tick: 185}
  task_62: {agent: agent_7, tick: 252}
  task_63: {agent: agent_1, tick: 699}
  task_64: {agent: agent_6, tick: 219}
  task_65: {agent: agent_3, tick: 616}
  task_66: {agent: agent_1, tick: 480}
  task_67: {agent: agent_0, tick: 408}
  task_68: {agent: agent_7, tick: 526}
  task_69: {agent: agent_8, tick: 193}
  task_70: {agent: agent_6, tick: 586}
  task_71: {agent: agent_0, tick: 308}
  task_72: {agent: agent_7, tick: 578}
  task_73: {agent: agent_9, tick: 675}
  task_74: {agent: agent_8, tick: 532}
  task_75: {agent: agent_8, tick: 476}
  task_76: {agent: agent_8, tick: 253}
  task_77: {agent: agent_6, tick: 699}
  task_78: {agent: agent_4, tick: 360}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 192}
  task_82: {agent: agent_5, tick: 217}
  task_83: {agent: agent_6, tick: 329}
  task_84: {agent: agent_2, tick: 626}
  task_85: {agent: agent_8, tick: 368}
  task_86: {agent: agent_8, tick: 701}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_6, tick: 503}
  task_89: {agent: agent_6, tick: 405}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 486}
  task_92: {agent: agent_0, tick: 245}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_3, tick: 255}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_9, tick: 352}
  task_97: {agent: agent_1, tick: 256}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_3, tick: 689}
wall_time_s: 0.368809122
