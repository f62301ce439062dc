mission: problem_2
approach: planner
seed: 122018
makespan_ticks: 808
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 237, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 496, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 491}
  task_1: {agent: agent_7, tick: 779}
  task_2: {agent: agent_3, tick: 195}
  task_3: {agent: agent_6, tick: 287}
  task_4: {agent: agent_9, tick: 58}
  task_5: {agent: agent_2, tick: 781}
  task_6: {agent: agent_1, tick: 338}
  task_7: {agent: agent_7, tick: 127}
  task_8: {agent: agent_0, tick: 404}
  task_9: {agent: agent_1, tick: 421}
  task_10: {agent: agent_1, tick: 646}
  task_11: {agent: agent_5, tick: 441}
  task_12: {agent: agent_0, tick: 104}
  task_13: {agent: agent_3, tick: 64}
  task_14: {agent: agent_4, tick: 533}
  task_15: {agent: agent_3, tick: 445}
  task_16: {agent: agent_5, tick: 707}
  task_17: {agent: agent_7, tick: 589}
  task_18: {agent: agent_4, tick: 687}
  task_19: {agent: agent_8, tick: 396}
  task_20: {agent: agent_4, tick: 481}
  task_21: {agent: agent_3, tick: 118}
  task_22: {agent: agent_4, tick: 745}
  task_23: {agent: agent_7, tick: 478}
  task_24: {agent: agent_7, tick: 405}
  task_25: {agent: agent_6, tick: 689}
  task_26: {agent: agent_0, tick: 199}
  task_27: {agent: agent_3, tick: 327}
  task_28: {agent: agent_6, tick: 61}
  task_29: {agent: agent_8, tick: 331}
  task_30: {agent: agent_5, tick: 93}
  task_31: {agent: agent_0, tick: 494}
  task_32: {agent: agent_5, tick: 309}
  task_33: {agent: agent_2, tick: 676}
  task_34: {agent: agent_8, tick: 196}
  task_35: {agent: agent_5, tick: 624}
  task_36: {agent: agent_4, tick: 626}
  task_37: {agent: agent_4, tick: 280}
  task_38: {agent: agent_2, tick: 471}
  task_39: {agent: agent_2, tick: 594}
  task_40: {agent: agent_2, tick: 415}
  task_41: {agent: agent_7, tick: 99}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 59}
  task_44: {agent: agent_4, tick: 322}
  task_45: {agent: agent_3, tick: 806}
  task_46: {agent: agent_7, tick: 319}
  task_47: {agent: agent_4, tick: 395}
  task_48: {agent: agent_0, tick: 450}
  task_49: {agent: agent_8, tick: 807}
  task_50: {agent: agent_5, tick: 348}
  task_51: {agent: agent_6, tick: 177}
  task_52: {agent: agent_6, tick: 204}
  task_53: {agent: agent_6, tick: 426}
  task_54: {agent: agent_0, tick: 59}
  task_55: {agent: agent_8, tick: 130}
  task_56: {agent: agent_3, tick: 162}
  task_57: {agent: agent_6, tick: 587}
  task_58: {agent: agent_4, tick: 238}
  task_59: {agent: agent_6, tick: 150}
  task_60: {agent: agent_0, tick: 293}
  task_61: {agent: agent_8, tick: 749}
  task_62: {agent: agent_1, tick: 142}
  task_63: {agent: agent_7, tick: 728}
  task_64: {agent: agent_5, tick: 160}
  task_65: {agent: agent_5, tick: 773}
  task_66: {agent: agent_7, tick: 635}
  task_67: {agent: agent_7, tick: 178}
  task_68: {agent: agent_9, tick: 114}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_3, tick: 752}
  task_71: {agent: agent_6, tick: 749}
  task_72: {agent: agent_1, tick: 535}
  task_73: {agent: agent_6, tick: 556}
  task_74: {agent: agent_5, tick: 214}
  task_75: {agent: agent_5, tick: 544}
  task_76: {agent: agent_4, tick: 140}
  task_77: {agent: agent_6, tick: 354}
  task_78: {agent: agent_2, tick: 360}
  task_79: {agent: agent_4, tick: 177}
  task_80: {agent: agent_3, tick: 707}
  task_81: {agent: agent_3, tick: 596}
  task_82: {agent: agent_3, tick: 405}
  task_83: {agent: agent_3, tick: 350}
  task_84: {agent: agent_4, tick: 73}
  task_85: {agent: agent_4, tick: 806}
  task_86: {agent: agent_8, tick: 620}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_3, tick: 640}
  task_89: {agent: agent_2, tick: 237}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 183}
  task_92: {agent: agent_6, tick: 806}
  task_93: {agent: agent_5, tick: 64}
  task_94: {agent: agent_5, tick: 488}
  task_95: {agent: agent_5, tick: 803}
  task_96: {agent: agent_0, tick: 150}
  task_97: {agent: agent_5, tick: 585}
  task_98: {agent: agent_8, tick: 457}
  task_99: {agent: agent_8, tick: 587}
wall_time_s: 0.313515703
