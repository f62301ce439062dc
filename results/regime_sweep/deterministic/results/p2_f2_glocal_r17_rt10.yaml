mission: problem_2
approach: glocal
seed: 122017
makespan_ticks: 863
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 258, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_6, tick: 629, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 585}
  task_1: {agent: agent_7, tick: 443}
  task_2: {agent: agent_4, tick: 681}
  task_3: {agent: agent_6, tick: 475}
  task_4: {agent: agent_7, tick: 61}
  task_5: {agent: agent_4, tick: 577}
  task_6: {agent: agent_1, tick: 189}
  task_7: {agent: agent_8, tick: 29}
  task_8: {agent: agent_9, tick: 201}
  task_9: {agent: agent_7, tick: 318}
  task_10: {agent: agent_7, tick: 269}
  task_11: {agent: agent_5, tick: 82}
  task_12: {agent: agent_6, tick: 128}
  task_13: {agent: agent_9, tick: 272}
  task_14: {agent: agent_4, tick: 255}
  task_15: {agent: agent_5, tick: 829}
  task_16: {agent: agent_4, tick: 298}
  task_17: {agent: agent_1, tick: 458}
  task_18: {agent: agent_8, tick: 538}
  task_19: {agent: agent_4, tick: 96}
  task_20: {agent: agent_0, tick: 183}
  task_21: {agent: agent_8, tick: 613}
  task_22: {agent: agent_0, tick: 359}
  task_23: {agent: agent_1, tick: 289}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_5, tick: 862}
  task_26: {agent: agent_0, tick: 554}
  task_27: {agent: agent_3, tick: 243}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_8, tick: 318}
  task_30: {agent: agent_5, tick: 169}
  task_31: {agent: agent_1, tick: 329}
  task_32: {agent: agent_8, tick: 192}
  task_33: {agent: agent_4, tick: 423}
  task_34: {agent: agent_4, tick: 620}
  task_35: {agent: agent_8, tick: 457}
  task_36: {agent: agent_4, tick: 652}
  task_37: {agent: agent_0, tick: 233}
  task_38: {agent: agent_6, tick: 520}
  task_39: {agent: agent_5, tick: 401}
  task_40: {agent: agent_6, tick: 239}
  task_41: {agent: agent_7, tick: 162}
  task_42: {agent: agent_2, tick: 229}
  task_43: {agent: agent_0, tick: 52}
  task_44: {agent: agent_5, tick: 362}
  task_45: {agent: agent_0, tick: 105}
  task_46: {agent: agent_1, tick: 124}
  task_47: {agent: agent_0, tick: 494}
  task_48: {agent: agent_3, tick: 54}
  task_49: {agent: agent_8, tick: 155}
  task_50: {agent: agent_3, tick: 100}
  task_51: {agent: agent_3, tick: 428}
  task_52: {agent: agent_3, tick: 484}
  task_53: {agent: agent_0, tick: 293}
  task_54: {agent: agent_1, tick: 594}
  task_55: {agent: agent_3, tick: 544}
  task_56: {agent: agent_5, tick: 129}
  task_57: {agent: agent_6, tick: 277}
  task_58: {agent: agent_4, tick: 485}
  task_59: {agent: agent_6, tick: 206}
  task_60: {agent: agent_9, tick: 470}
  task_61: {agent: agent_9, tick: 147}
  task_62: {agent: agent_7, tick: 523}
  task_63: {agent: agent_7, tick: 393}
  task_64: {agent: agent_6, tick: 397}
  task_65: {agent: agent_3, tick: 329}
  task_66: {agent: agent_7, tick: 28}
  task_67: {agent: agent_9, tick: 618}
  task_68: {agent: agent_7, tick: 620}
  task_69: {agent: agent_8, tick: 349}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_8, tick: 237}
  task_72: {agent: agent_1, tick: 407}
  task_73: {agent: agent_0, tick: 611}
  task_74: {agent: agent_3, tick: 610}
  task_75: {agent: agent_3, tick: 649}
  task_76: {agent: agent_8, tick: 409}
  task_77: {agent: agent_4, tick: 360}
  task_78: {agent: agent_5, tick: 327}
  task_79: {agent: agent_3, tick: 458}
  task_80: {agent: agent_5, tick: 534}
  task_81: {agent: agent_9, tick: 677}
  task_82: {agent: agent_5, tick: 788}
  task_83: {agent: agent_3, tick: 265}
  task_84: {agent: agent_2, tick: 156}
  task_85: {agent: agent_9, tick: 363}
  task_86: {agent: agent_4, tick: 201}
  task_87: {agent: agent_7, tick: 115}
  task_88: {agent: agent_5, tick: 700}
  task_89: {agent: agent_6, tick: 577}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 547}
  task_92: {agent: agent_3, tick: 224}
  task_93: {agent: agent_3, tick: 145}
  task_94: {agent: agent_6, tick: 353}
  task_95: {agent: agent_3, tick: 359}
  task_96: {agent: agent_1, tick: 551}
  task_97: {agent: agent_9, tick: 392}
  task_98: {agent: agent_5, tick: 634}
  task_99: {agent: agent_4, tick: 168}
wall_time_s: 0.124899484
