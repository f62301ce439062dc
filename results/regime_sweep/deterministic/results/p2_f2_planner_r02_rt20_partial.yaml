mission: problem_2
approach: planner
seed: 122002
makespan_ticks: 764
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_9, tick: 596, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 495}
  task_1: {agent: agent_1, tick: 161}
  task_2: {agent: agent_4, tick: 306}
  task_3: {agent: agent_5, tick: 131}
  task_4: {agent: agent_9, tick: 280}
  task_5: {agent: agent_4, tick: 405}
  task_6: {agent: agent_7, tick: 506}
  task_7: {agent: agent_7, tick: 134}
  task_8: {agent: agent_3, tick: 751}
  task_9: {agent: agent_1, tick: 280}
  task_10: {agent: agent_7, tick: 336}
  task_11: {agent: agent_8, tick: 442}
  task_12: {agent: agent_6, tick: 139}
  task_13: {agent: agent_4, tick: 580}
  task_14: {agent: agent_6, tick: 360}
  task_15: {agent: agent_8, tick: 678}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_5, tick: 429}
  task_18: {agent: agent_4, tick: 161}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_0, tick: 694}
  task_21: {agent: agent_8, tick: 544}
  task_22: {agent: agent_9, tick: 437}
  task_23: {agent: agent_1, tick: 410}
  task_24: {agent: agent_1, tick: 720}
  task_25: {agent: agent_6, tick: 680}
  task_26: {agent: agent_0, tick: 763}
  task_27: {agent: agent_4, tick: 680}
  task_28: {agent: agent_2, tick: 290}
  task_29: {agent: agent_8, tick: 761}
  task_30: {agent: agent_2, tick: 472}
  task_31: {agent: agent_1, tick: 450}
  task_32: {agent: agent_5, tick: 458}
  task_33: {agent: agent_2, tick: 361}
  task_34: {agent: agent_4, tick: 448}
  task_35: {agent: agent_3, tick: 386}
  task_36: {agent: agent_4, tick: 348}
  task_37: {agent: agent_3, tick: 288}
  task_38: {agent: agent_6, tick: 400}
  task_39: {agent: agent_6, tick: 89}
  task_40: {agent: agent_6, tick: 451}
  task_41: {agent: agent_0, tick: 99}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 577}
  task_44: {agent: agent_3, tick: 247}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 230}
  task_47: {agent: agent_3, tick: 180}
  task_48: {agent: agent_9, tick: 161}
  task_49: {agent: agent_3, tick: 696}
  task_50: {agent: agent_4, tick: 658}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_0, tick: 311}
  task_54: {agent: agent_9, tick: 659}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_8, tick: 489}
  task_57: {agent: agent_6, tick: 242}
  task_58: {agent: agent_5, tick: 358}
  task_59: {agent: agent_6, tick: 306}
  task_60: {agent: agent_9, tick: 346}
  task_61: {agent: agent_4, tick: 747}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 110}
  task_64: {agent: agent_6, tick: 534}
  task_65: {agent: agent_2, tick: 694}
  task_66: {agent: agent_7, tick: 706}
  task_67: {agent: agent_7, tick: 81}
  task_68: {agent: agent_9, tick: 249}
  task_69: {agent: agent_8, tick: 106}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 503}
  task_72: {agent: agent_8, tick: 129}
  task_73: {agent: agent_9, tick: 543}
  task_74: {agent: agent_4, tick: 543}
  task_75: {agent: agent_3, tick: 363}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 113}
  task_78: {agent: agent_5, tick: 284}
  task_79: {agent: agent_5, tick: 93}
  task_80: {agent: agent_5, tick: 751}
  task_81: {agent: agent_0, tick: 579}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_0, tick: 447}
  task_84: {agent: agent_2, tick: 572}
  task_85: {agent: agent_4, tick: 280}
  task_86: {agent: agent_8, tick: 282}
  task_87: {agent: agent_7, tick: 445}
  task_88: {agent: agent_2, tick: 744}
  task_89: {agent: agent_5, tick: 539}
  task_90: {agent: agent_6, tick: 750}
  task_91: {agent: agent_9, tick: 141}
  task_92: {agent: agent_0, tick: 424}
  task_93: {agent: agent_2, tick: 442}
  task_94: {agent: agent_4, tick: 492}
  task_95: {agent: agent_8, tick: 313}
  task_96: {agent: agent_9, tick: 714}
  task_97: {agent: agent_0, tick: 284}
  task_98: {agent: agent_3, tick: 544}
  task_99: {agent: agent_5, tick: 669}
wall_time_s: 0.34989877
