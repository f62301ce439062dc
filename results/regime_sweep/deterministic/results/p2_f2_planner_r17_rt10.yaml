mission: problem_2
approach: planner
seed: 122017
makespan_ticks: 772
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 258, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 428, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 747}
  task_1: {agent: agent_7, tick: 596}
  task_2: {agent: agent_6, tick: 409}
  task_3: {agent: agent_3, tick: 531}
  task_4: {agent: agent_7, tick: 61}
  task_5: {agent: agent_5, tick: 651}
  task_6: {agent: agent_1, tick: 189}
  task_7: {agent: agent_8, tick: 29}
  task_8: {agent: agent_9, tick: 201}
  task_9: {agent: agent_7, tick: 352}
  task_10: {agent: agent_7, tick: 303}
  task_11: {agent: agent_5, tick: 82}
  task_12: {agent: agent_6, tick: 128}
  task_13: {agent: agent_9, tick: 283}
  task_14: {agent: agent_4, tick: 255}
  task_15: {agent: agent_4, tick: 686}
  task_16: {agent: agent_3, tick: 575}
  task_17: {agent: agent_1, tick: 624}
  task_18: {agent: agent_8, tick: 640}
  task_19: {agent: agent_4, tick: 96}
  task_20: {agent: agent_0, tick: 183}
  task_21: {agent: agent_5, tick: 769}
  task_22: {agent: agent_0, tick: 727}
  task_23: {agent: agent_1, tick: 490}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_4, tick: 582}
  task_26: {agent: agent_0, tick: 563}
  task_27: {agent: agent_3, tick: 243}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_6, tick: 681}
  task_30: {agent: agent_5, tick: 169}
  task_31: {agent: agent_0, tick: 400}
  task_32: {agent: agent_8, tick: 192}
  task_33: {agent: agent_3, tick: 642}
  task_34: {agent: agent_5, tick: 694}
  task_35: {agent: agent_8, tick: 399}
  task_36: {agent: agent_8, tick: 579}
  task_37: {agent: agent_0, tick: 233}
  task_38: {agent: agent_6, tick: 576}
  task_39: {agent: agent_5, tick: 389}
  task_40: {agent: agent_6, tick: 239}
  task_41: {agent: agent_7, tick: 162}
  task_42: {agent: agent_2, tick: 229}
  task_43: {agent: agent_0, tick: 52}
  task_44: {agent: agent_5, tick: 420}
  task_45: {agent: agent_0, tick: 105}
  task_46: {agent: agent_1, tick: 124}
  task_47: {agent: agent_3, tick: 771}
  task_48: {agent: agent_3, tick: 54}
  task_49: {agent: agent_8, tick: 155}
  task_50: {agent: agent_3, tick: 100}
  task_51: {agent: agent_0, tick: 479}
  task_52: {agent: agent_0, tick: 505}
  task_53: {agent: agent_8, tick: 421}
  task_54: {agent: agent_1, tick: 760}
  task_55: {agent: agent_5, tick: 572}
  task_56: {agent: agent_5, tick: 129}
  task_57: {agent: agent_6, tick: 292}
  task_58: {agent: agent_5, tick: 508}
  task_59: {agent: agent_6, tick: 206}
  task_60: {agent: agent_9, tick: 349}
  task_61: {agent: agent_9, tick: 147}
  task_62: {agent: agent_7, tick: 457}
  task_63: {agent: agent_7, tick: 546}
  task_64: {agent: agent_6, tick: 483}
  task_65: {agent: agent_4, tick: 463}
  task_66: {agent: agent_7, tick: 28}
  task_67: {agent: agent_7, tick: 668}
  task_68: {agent: agent_1, tick: 339}
  task_69: {agent: agent_8, tick: 297}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_8, tick: 237}
  task_72: {agent: agent_8, tick: 321}
  task_73: {agent: agent_0, tick: 621}
  task_74: {agent: agent_8, tick: 496}
  task_75: {agent: agent_8, tick: 536}
  task_76: {agent: agent_3, tick: 347}
  task_77: {agent: agent_3, tick: 704}
  task_78: {agent: agent_5, tick: 336}
  task_79: {agent: agent_8, tick: 350}
  task_80: {agent: agent_4, tick: 396}
  task_81: {agent: agent_6, tick: 725}
  task_82: {agent: agent_4, tick: 646}
  task_83: {agent: agent_3, tick: 276}
  task_84: {agent: agent_2, tick: 156}
  task_85: {agent: agent_0, tick: 363}
  task_86: {agent: agent_4, tick: 201}
  task_87: {agent: agent_7, tick: 115}
  task_88: {agent: agent_6, tick: 769}
  task_89: {agent: agent_6, tick: 632}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_8, tick: 746}
  task_92: {agent: agent_3, tick: 224}
  task_93: {agent: agent_3, tick: 145}
  task_94: {agent: agent_6, tick: 369}
  task_95: {agent: agent_4, tick: 321}
  task_96: {agent: agent_1, tick: 717}
  task_97: {agent: agent_1, tick: 523}
  task_98: {agent: agent_4, tick: 522}
  task_99: {agent: agent_4, tick: 168}
wall_time_s: 0.353976603
