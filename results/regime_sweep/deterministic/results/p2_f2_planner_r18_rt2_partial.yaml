mission: problem_2
approach: planner
seed: 122018
makespan_ticks: 679
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 237, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_0, tick: 476, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 442}
  task_1: {agent: agent_7, tick: 300}
  task_2: {agent: agent_3, tick: 195}
  task_3: {agent: agent_2, tick: 432}
  task_4: {agent: agent_9, tick: 58}
  task_5: {agent: agent_6, tick: 595}
  task_6: {agent: agent_7, tick: 651}
  task_7: {agent: agent_7, tick: 127}
  task_8: {agent: agent_0, tick: 675}
  task_9: {agent: agent_1, tick: 538}
  task_10: {agent: agent_1, tick: 448}
  task_11: {agent: agent_4, tick: 361}
  task_12: {agent: agent_0, tick: 104}
  task_13: {agent: agent_3, tick: 64}
  task_14: {agent: agent_2, tick: 466}
  task_15: {agent: agent_5, tick: 424}
  task_16: {agent: agent_4, tick: 664}
  task_17: {agent: agent_7, tick: 587}
  task_18: {agent: agent_6, tick: 662}
  task_19: {agent: agent_5, tick: 604}
  task_20: {agent: agent_9, tick: 305}
  task_21: {agent: agent_3, tick: 118}
  task_22: {agent: agent_6, tick: 537}
  task_23: {agent: agent_1, tick: 301}
  task_24: {agent: agent_7, tick: 403}
  task_25: {agent: agent_5, tick: 339}
  task_26: {agent: agent_0, tick: 199}
  task_27: {agent: agent_5, tick: 310}
  task_28: {agent: agent_6, tick: 61}
  task_29: {agent: agent_0, tick: 559}
  task_30: {agent: agent_5, tick: 93}
  task_31: {agent: agent_1, tick: 341}
  task_32: {agent: agent_4, tick: 534}
  task_33: {agent: agent_3, tick: 623}
  task_34: {agent: agent_8, tick: 196}
  task_35: {agent: agent_4, tick: 471}
  task_36: {agent: agent_4, tick: 400}
  task_37: {agent: agent_6, tick: 289}
  task_38: {agent: agent_2, tick: 389}
  task_39: {agent: agent_2, tick: 678}
  task_40: {agent: agent_2, tick: 576}
  task_41: {agent: agent_7, tick: 99}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 59}
  task_44: {agent: agent_3, tick: 671}
  task_45: {agent: agent_3, tick: 384}
  task_46: {agent: agent_7, tick: 519}
  task_47: {agent: agent_9, tick: 386}
  task_48: {agent: agent_9, tick: 549}
  task_49: {agent: agent_8, tick: 347}
  task_50: {agent: agent_8, tick: 286}
  task_51: {agent: agent_6, tick: 177}
  task_52: {agent: agent_6, tick: 204}
  task_53: {agent: agent_9, tick: 504}
  task_54: {agent: agent_0, tick: 59}
  task_55: {agent: agent_8, tick: 130}
  task_56: {agent: agent_3, tick: 162}
  task_57: {agent: agent_2, tick: 613}
  task_58: {agent: agent_4, tick: 238}
  task_59: {agent: agent_6, tick: 150}
  task_60: {agent: agent_0, tick: 285}
  task_61: {agent: agent_0, tick: 415}
  task_62: {agent: agent_1, tick: 142}
  task_63: {agent: agent_5, tick: 385}
  task_64: {agent: agent_5, tick: 160}
  task_65: {agent: agent_5, tick: 534}
  task_66: {agent: agent_5, tick: 637}
  task_67: {agent: agent_7, tick: 178}
  task_68: {agent: agent_9, tick: 114}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 339}
  task_71: {agent: agent_4, tick: 579}
  task_72: {agent: agent_5, tick: 667}
  task_73: {agent: agent_6, tick: 347}
  task_74: {agent: agent_5, tick: 214}
  task_75: {agent: agent_4, tick: 447}
  task_76: {agent: agent_4, tick: 140}
  task_77: {agent: agent_2, tick: 531}
  task_78: {agent: agent_6, tick: 419}
  task_79: {agent: agent_4, tick: 177}
  task_80: {agent: agent_8, tick: 639}
  task_81: {agent: agent_8, tick: 577}
  task_82: {agent: agent_5, tick: 477}
  task_83: {agent: agent_0, tick: 336}
  task_84: {agent: agent_4, tick: 73}
  task_85: {agent: agent_9, tick: 654}
  task_86: {agent: agent_3, tick: 534}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_2, tick: 305}
  task_89: {agent: agent_2, tick: 237}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 183}
  task_92: {agent: agent_0, tick: 474}
  task_93: {agent: agent_5, tick: 64}
  task_94: {agent: agent_4, tick: 313}
  task_95: {agent: agent_8, tick: 677}
  task_96: {agent: agent_0, tick: 150}
  task_97: {agent: agent_7, tick: 455}
  task_98: {agent: agent_8, tick: 538}
  task_99: {agent: agent_3, tick: 446}
wall_time_s: 0.337301065
