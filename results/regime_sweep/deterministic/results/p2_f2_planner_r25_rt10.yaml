mission: problem_2
approach: planner
seed: 122025
makespan_ticks: 796
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 173, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 502, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 435}
  task_1: {agent: agent_7, tick: 339}
  task_2: {agent: agent_3, tick: 196}
  task_3: {agent: agent_2, tick: 250}
  task_4: {agent: agent_0, tick: 140}
  task_5: {agent: agent_6, tick: 271}
  task_6: {agent: agent_0, tick: 685}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_0, tick: 383}
  task_9: {agent: agent_1, tick: 480}
  task_10: {agent: agent_7, tick: 218}
  task_11: {agent: agent_3, tick: 411}
  task_12: {agent: agent_9, tick: 556}
  task_13: {agent: agent_9, tick: 130}
  task_14: {agent: agent_2, tick: 214}
  task_15: {agent: agent_5, tick: 333}
  task_16: {agent: agent_8, tick: 303}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_9, tick: 350}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 707}
  task_21: {agent: agent_3, tick: 304}
  task_22: {agent: agent_6, tick: 331}
  task_23: {agent: agent_5, tick: 137}
  task_24: {agent: agent_7, tick: 473}
  task_25: {agent: agent_2, tick: 377}
  task_26: {agent: agent_0, tick: 766}
  task_27: {agent: agent_5, tick: 291}
  task_28: {agent: agent_6, tick: 710}
  task_29: {agent: agent_0, tick: 493}
  task_30: {agent: agent_5, tick: 244}
  task_31: {agent: agent_1, tick: 170}
  task_32: {agent: agent_3, tick: 603}
  task_33: {agent: agent_6, tick: 648}
  task_34: {agent: agent_3, tick: 147}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 73}
  task_37: {agent: agent_0, tick: 794}
  task_38: {agent: agent_2, tick: 733}
  task_39: {agent: agent_6, tick: 78}
  task_40: {agent: agent_6, tick: 589}
  task_41: {agent: agent_7, tick: 684}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 788}
  task_44: {agent: agent_3, tick: 778}
  task_45: {agent: agent_0, tick: 582}
  task_46: {agent: agent_1, tick: 130}
  task_47: {agent: agent_9, tick: 620}
  task_48: {agent: agent_9, tick: 149}
  task_49: {agent: agent_8, tick: 501}
  task_50: {agent: agent_4, tick: 114}
  task_51: {agent: agent_8, tick: 793}
  task_52: {agent: agent_3, tick: 669}
  task_53: {agent: agent_3, tick: 103}
  task_54: {agent: agent_7, tick: 626}
  task_55: {agent: agent_8, tick: 382}
  task_56: {agent: agent_3, tick: 249}
  task_57: {agent: agent_6, tick: 549}
  task_58: {agent: agent_3, tick: 725}
  task_59: {agent: agent_6, tick: 484}
  task_60: {agent: agent_9, tick: 89}
  task_61: {agent: agent_0, tick: 328}
  task_62: {agent: agent_9, tick: 766}
  task_63: {agent: agent_7, tick: 288}
  task_64: {agent: agent_3, tick: 364}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_1, tick: 374}
  task_67: {agent: agent_7, tick: 86}
  task_68: {agent: agent_7, tick: 379}
  task_69: {agent: agent_5, tick: 492}
  task_70: {agent: agent_6, tick: 733}
  task_71: {agent: agent_0, tick: 112}
  task_72: {agent: agent_7, tick: 724}
  task_73: {agent: agent_9, tick: 481}
  task_74: {agent: agent_3, tick: 472}
  task_75: {agent: agent_3, tick: 86}
  task_76: {agent: agent_3, tick: 574}
  task_77: {agent: agent_2, tick: 795}
  task_78: {agent: agent_6, tick: 157}
  task_79: {agent: agent_8, tick: 768}
  task_80: {agent: agent_8, tick: 658}
  task_81: {agent: agent_8, tick: 131}
  task_82: {agent: agent_2, tick: 552}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_2, tick: 618}
  task_85: {agent: agent_9, tick: 284}
  task_86: {agent: agent_8, tick: 715}
  task_87: {agent: agent_7, tick: 571}
  task_88: {agent: agent_6, tick: 790}
  task_89: {agent: agent_2, tick: 688}
  task_90: {agent: agent_2, tick: 447}
  task_91: {agent: agent_4, tick: 69}
  task_92: {agent: agent_0, tick: 258}
  task_93: {agent: agent_2, tick: 319}
  task_94: {agent: agent_6, tick: 385}
  task_95: {agent: agent_8, tick: 103}
  task_96: {agent: agent_1, tick: 294}
  task_97: {agent: agent_9, tick: 374}
  task_98: {agent: agent_5, tick: 401}
  task_99: {agent: agent_8, tick: 236}
wall_time_s: 0.317513803
